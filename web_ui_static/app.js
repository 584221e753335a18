// The Swima swarm mission page: polls /api/state, shows the live frame, keeps plots over
// simulated time and sends the controls to /api/control. For a replay (`swarm replay --serve`:
// GET /api/limits names its span) it also shows a time slider that seeks. No framework; uPlot
// for the plots.
'use strict';

(() => {
  const STATE_PERIOD_MS = 250;  // /api/state polling
  const FRAME_POLL_MS = 200;    // /frame.jpg polling, when the MJPEG stream is refused
  const PLOT_PERIOD_MS = 500;   // redraw the plots at most this often
  const MAX_POINTS = 2000;      // history points per series (older ones are thinned)
  const SEEK_PERIOD_MS = 150;   // while the slider is dragged, at most one seek this often

  const $ = (id) => document.getElementById(id);

  // ---- formatting

  const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
  const fixed = (v, digits) => (isNum(v) ? v.toFixed(digits) : '-');

  function formatSimTime(t) {
    if (!isNum(t)) return '-';
    const minutes = Math.floor(t / 60);
    const seconds = t - minutes * 60;
    return `${t.toFixed(1)} s (${minutes}:${seconds.toFixed(1).padStart(4, '0')})`;
  }

  function setText(id, text) {
    const el = $(id);
    if (el.textContent !== text) el.textContent = text;
  }

  // ---- connection badge and control status

  function setConnection(kind, text) {
    const el = $('connection');
    el.className = `badge badge-${kind}`;
    setText('connection', text);
  }

  function setControlStatus(text, isError) {
    const el = $('control-status');
    el.textContent = text;
    el.classList.toggle('error', Boolean(isError));
  }

  // ---- mission metrics

  function renderMetrics(state) {
    const simTime = $('sim-time');
    simTime.dataset.value = isNum(state.sim_time_s) ? String(state.sim_time_s) : '';
    setText('sim-time', formatSimTime(state.sim_time_s));

    const runState = $('run-state');
    const paused = state.paused === true;
    runState.dataset.value = paused ? 'paused' : 'running';
    runState.className = paused ? 'paused' : 'running';
    setText('run-state', paused ? 'paused' : 'running');
    $('pause').setAttribute('aria-pressed', String(paused));
    $('resume').setAttribute('aria-pressed', String(!paused));

    setText('mode', typeof state.mode === 'string' ? state.mode : '-');
    // requested (--realtime, the speed control) and measured by the server over the last seconds
    setText('realtime-factor', isNum(state.realtime_factor) ? `${fixed(state.realtime_factor, 2)} x` : '-');
    setText('measured-realtime-factor',
            isNum(state.measured_realtime_factor) ? `${fixed(state.measured_realtime_factor, 2)} x` : '-');
    setText('phase', typeof state.phase === 'string' ? state.phase : '-');
    const coverage = state.coverage_fraction;
    setText('coverage', isNum(coverage) ? `${(coverage * 100).toFixed(1)} %` : '-');
    $('coverage-bar').value = isNum(coverage) ? Math.min(Math.max(coverage, 0), 1) : 0;
    setText('map-error', fixed(state.map_nrmse, 3));
    setText('agents-alive',
            isNum(state.agents_alive) ? `${state.agents_alive} / ${fixed(state.agents_total, 0)}` : '-');
    followSlider(state.sim_time_s);
  }

  // ---- agents table: one row per agent, kept by id

  function renderAgents(agents) {
    const tbody = $('agents-table').querySelector('tbody');
    const rows = new Map();
    for (const tr of tbody.rows) rows.set(tr.dataset.agentId, tr);
    const sorted = Array.isArray(agents) ? [...agents].sort((a, b) => a.id - b.id) : [];
    const seen = new Set();
    sorted.forEach((agent, index) => {
      const key = String(agent.id);
      seen.add(key);
      let tr = rows.get(key);
      if (!tr) {
        tr = document.createElement('tr');
        tr.dataset.agentId = key;
        tr.setAttribute('data-testid', 'agent-row');
        for (let i = 0; i < 5; ++i) tr.appendChild(document.createElement('td'));
      }
      if (tbody.rows[index] !== tr) tbody.insertBefore(tr, tbody.rows[index] || null);
      const firmware = typeof agent.firmware_state === 'string' ? agent.firmware_state : '-';
      const cells = [
        key,
        fixed(agent.battery_v, 3),
        isNum(agent.soc) ? `${(agent.soc * 100).toFixed(0)} %` : '-',
        firmware,
        fixed(agent.heading_error_deg, 1),
      ];
      cells.forEach((text, i) => {
        if (tr.cells[i].textContent !== text) tr.cells[i].textContent = text;
      });
      tr.className = `firmware-${firmware.replace(/[^a-z0-9_-]/gi, '')}`;
    });
    for (const [key, tr] of rows) {
      if (!seen.has(key)) tr.remove();
    }
  }

  // ---- history and plots (uPlot)

  const history = {t: [], batteryMean: [], batteryMin: [], coverage: [], mapError: []};
  let minSampleDt = 0;  // grows as the history is thinned

  function resetHistory() {
    for (const key of Object.keys(history)) history[key] = [];
    minSampleDt = 0;
  }

  function record(state) {
    const t = state.sim_time_s;
    if (!isNum(t)) return;
    const last = history.t.length ? history.t[history.t.length - 1] : null;
    if (last !== null) {
      if (t < last) {
        resetHistory();  // a new run
      } else if (t === last || t - last < minSampleDt) {
        return;
      }
    }
    const volts = (Array.isArray(state.agents) ? state.agents : [])
                      .map((a) => a.battery_v)
                      .filter(isNum);
    history.t.push(t);
    history.batteryMean.push(volts.length ? volts.reduce((s, v) => s + v, 0) / volts.length : null);
    history.batteryMin.push(volts.length ? Math.min(...volts) : null);
    history.coverage.push(isNum(state.coverage_fraction) ? state.coverage_fraction * 100 : null);
    history.mapError.push(isNum(state.map_nrmse) ? state.map_nrmse : null);
    if (history.t.length > MAX_POINTS) {
      // keep every other point: the whole run stays visible in bounded memory
      for (const key of Object.keys(history)) history[key] = history[key].filter((_, i) => i % 2 === 0);
      const span = history.t[history.t.length - 1] - history.t[0];
      minSampleDt = Math.max(minSampleDt * 2, span / MAX_POINTS);
    }
  }

  const plots = [];

  function makePlot(elementId, title, yLabel, series) {
    const el = $(elementId);
    const options = {
      title,
      width: Math.max(el.clientWidth, 300),
      height: 170,
      scales: {x: {time: false}},
      axes: [{label: 'simulated time (s)'}, {label: yLabel}],
      series: [{label: 't (s)'}, ...series],
    };
    const plot = new uPlot(options, [[], ...series.map(() => [])], el);
    plots.push({el, plot, data: () => [history.t, ...series.map((s) => history[s.key])]});
  }

  function setupPlots() {
    if (typeof uPlot === 'undefined') {
      setText('plots-status', 'Plots unavailable: uPlot is not installed (run `npm install` in web_ui_static/).');
      return;
    }
    makePlot('plot-battery', 'Battery', 'V', [
      {label: 'mean', key: 'batteryMean', stroke: '#1f8a8a', width: 2},
      {label: 'min', key: 'batteryMin', stroke: '#c0392b', width: 2},
    ]);
    makePlot('plot-coverage', 'Coverage', '%', [
      {label: 'coverage', key: 'coverage', stroke: '#2e6fbd', width: 2},
    ]);
    makePlot('plot-map-error', 'Map error', 'NRMSE', [
      {label: 'NRMSE', key: 'mapError', stroke: '#8e44ad', width: 2},
    ]);
    window.addEventListener('resize', () => {
      for (const p of plots) p.plot.setSize({width: Math.max(p.el.clientWidth, 300), height: 170});
    });
    setInterval(() => {
      for (const p of plots) p.plot.setData(p.data());
    }, PLOT_PERIOD_MS);
  }

  // ---- state polling

  async function pollState() {
    try {
      const res = await fetch('/api/state', {cache: 'no-store'});
      if (res.status === 503) {
        setConnection('wait', 'waiting for the mission');
      } else if (!res.ok) {
        setConnection('bad', `state: HTTP ${res.status}`);
      } else {
        const state = await res.json();
        setConnection('ok', 'live');
        renderMetrics(state);
        renderAgents(state.agents);
        record(state);
      }
    } catch (error) {
      setConnection('bad', 'disconnected');
    } finally {
      setTimeout(pollState, STATE_PERIOD_MS);
    }
  }

  // ---- live frame: the MJPEG stream, or /frame.jpg polling when the stream is refused

  let polling = false;
  let frameUrl = null;

  async function pollFrame() {
    try {
      const res = await fetch('/frame.jpg', {cache: 'no-store'});
      if (res.ok) {
        const blob = await res.blob();
        const url = URL.createObjectURL(blob);
        $('frame').src = url;
        if (frameUrl) URL.revokeObjectURL(frameUrl);
        frameUrl = url;
        const t = Number(res.headers.get('X-Sim-Time-S'));
        const seq = res.headers.get('X-Frame-Sequence');
        $('frame').dataset.simTime = String(t);
        $('frame').dataset.sequence = String(seq);
        setText('frame-info', `frame ${seq} at t = ${fixed(t, 1)} s (polling /frame.jpg)`);
      }
    } catch (error) {
      setText('frame-info', 'no frame (disconnected)');
    } finally {
      setTimeout(pollFrame, FRAME_POLL_MS);
    }
  }

  function setupFrame() {
    if (replay) {
      // each seek's frame, with its simulated time (X-Sim-Time-S), rather than a stream
      polling = true;
      pollFrame();
      return;
    }
    const img = $('frame');
    img.addEventListener('load', () => {
      if (!polling) setText('frame-info', 'live stream (MJPEG)');
    });
    img.addEventListener('error', () => {
      if (polling) return;
      polling = true;  // too many viewers, or no stream: poll single frames instead
      pollFrame();
    });
    img.src = '/stream.mjpg';
  }

  // ---- controls

  async function sendControl(body, label) {
    setControlStatus(`${label}: sending`);
    try {
      const res = await fetch('/api/control', {
        method: 'POST',
        headers: {'Content-Type': 'application/json'},
        body: JSON.stringify(body),
      });
      const reply = await res.json().catch(() => ({}));
      if (res.status === 202) {
        setControlStatus(`${label}: accepted`);
      } else {
        setControlStatus(`${label}: refused (HTTP ${res.status}) ${reply.error || ''}`, true);
      }
    } catch (error) {
      setControlStatus(`${label}: ${error.message}`, true);
    }
  }

  // What the server accepts (GET /api/limits, from the constant the pond uses too); the page
  // keeps no copy of its own. Until it has arrived the page checks only that a factor is > 0.
  let speedRange = null;

  async function loadLimits() {
    try {
      const res = await fetch('/api/limits', {cache: 'no-store'});
      const limits = res.ok ? await res.json() : null;
      const range = limits && limits.realtime_factor;
      if (range && isNum(range.min) && isNum(range.max)) {
        speedRange = range;
        $('speed').min = String(range.min);
        $('speed').max = String(range.max);
        $('speed').title = `real-time factor, ${range.min} to ${range.max}`;
      }
      const span = limits && limits.replay;
      if (span && isNum(span.start_s) && isNum(span.end_s)) setupReplay(span);
    } catch (error) {
      // the server will still refuse an out-of-range factor
    }
  }

  // ---- replay: the time slider (only when GET /api/limits names a recording's span)

  let replay = null;
  let dragging = false;     // the slider is held: the state does not move it meanwhile
  let seekInFlight = false;
  let seekWanted = null;    // the newest slider time not yet sent
  let lastSeekAt = 0;

  function setupReplay(span) {
    replay = span;
    const slider = $('time-slider');
    slider.min = String(span.start_s);
    slider.max = String(span.end_s);
    slider.value = String(span.start_s);
    setText('replay-span', `recorded ${formatSimTime(span.start_s)} to ${formatSimTime(span.end_s)}`);
    $('replay-panel').hidden = false;
    $('kill-row').hidden = true;  // a recording cannot be changed
    document.title = 'Swima swarm - replay';
    slider.addEventListener('pointerdown', () => { dragging = true; });
    slider.addEventListener('input', () => requestSeek(Number(slider.value), false));
    slider.addEventListener('change', () => {
      dragging = false;
      requestSeek(Number(slider.value), true);
    });
  }

  // Sends the newest slider time: at once on release, else at most every SEEK_PERIOD_MS, and
  // never two at a time (the newest waiting one goes when the last is answered).
  function requestSeek(t, now) {
    seekWanted = t;
    if (seekInFlight) return;
    const wait = now ? 0 : Math.max(0, lastSeekAt + SEEK_PERIOD_MS - Date.now());
    if (wait > 0) {
      setTimeout(() => { if (seekWanted !== null && !seekInFlight) requestSeek(seekWanted, true); }, wait);
      return;
    }
    const value = seekWanted;
    seekWanted = null;
    seekInFlight = true;
    lastSeekAt = Date.now();
    sendControl({command: 'seek', value}, `seek to ${fixed(value, 1)} s`).finally(() => {
      seekInFlight = false;
      if (seekWanted !== null) requestSeek(seekWanted, true);
    });
  }

  function followSlider(t) {
    if (!replay || !isNum(t) || dragging || seekInFlight || seekWanted !== null) return;
    const slider = $('time-slider');
    if (Number(slider.value) !== t) slider.value = String(t);
  }

  function setSpeed() {
    const factor = Number($('speed').value);
    if (!Number.isFinite(factor) || factor <= 0) {
      setControlStatus('speed: the real-time factor must be a number > 0', true);
      return;
    }
    if (speedRange && (factor < speedRange.min || factor > speedRange.max)) {
      setControlStatus(`speed: the real-time factor must be between ${speedRange.min} and ` +
                       `${speedRange.max}, got ${factor}`, true);
      return;
    }
    sendControl({command: 'speed', value: factor}, `speed ${factor} x`);
  }

  function killAgent() {
    const id = Number($('kill-id').value);
    if (!Number.isInteger(id) || id < 0) {
      setControlStatus('kill: the agent id must be an integer >= 0', true);
      return;
    }
    sendControl({command: 'kill', agent_id: id}, `kill agent ${id}`);
  }

  function setupControls() {
    $('pause').addEventListener('click', () => sendControl({command: 'pause'}, 'pause'));
    $('resume').addEventListener('click', () => sendControl({command: 'resume'}, 'resume'));
    $('set-speed').addEventListener('click', setSpeed);
    $('speed').addEventListener('keydown', (e) => {
      if (e.key === 'Enter') setSpeed();
    });
    $('kill').addEventListener('click', killAgent);
    $('kill-id').addEventListener('keydown', (e) => {
      if (e.key === 'Enter') killAgent();
    });
  }

  setupControls();
  setupPlots();
  loadLimits().finally(() => {
    setupFrame();  // a replay's frames are polled, a live run's streamed
    pollState();
  });
})();
