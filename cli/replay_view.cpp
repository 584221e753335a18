#include "replay_view.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "mission_server/frame_builder.h"
#include "mission_server/inputs.h"
#include "mission_server/ui_state.h"
#include "recorded_steps.h"
#include "sim/sim_options.h"
#include "swima/render/jpeg_codec.h"

namespace swima::cli {
namespace {

// The trail's window: kTrailMaxPoints points, one every kTrailEverySteps lockstep steps.
constexpr double kWindowS =
    static_cast<double>(server::kTrailMaxPoints * server::kTrailEverySteps) * sim::kControlStepS;
// The web UI's frames: the live server's JPEG quality (server_render.cpp Render)
constexpr int kJpegQuality = 75;

mcap::Timestamp Ns(double t_s) {
  return t_s > 0 ? static_cast<mcap::Timestamp>(std::llround(t_s * 1e9)) : 0;
}

render::RenderOptions RenderOptionsFor(const mission::Mission& m) {
  render::RenderOptions ro = render::MakeDefaultRenderOptions();
  ro.width_px = m.outputs.frame_width;  // as the live server's MakeRenderer
  ro.height_px = m.outputs.frame_height;
  return ro;
}

// The first step's clock (from the earliest chunk that has one) and the last clock (from the
// latest), through the chunk indexes alone.
web::ReplaySpan SpanOf(const mcap::Reader& r, const std::string& file) {
  std::vector<mcap::ChunkIndex> chunks = r.chunk_indexes();
  std::optional<double> first, last;
  std::sort(chunks.begin(), chunks.end(), [](const auto& a, const auto& b) {
    return a.message_start_time < b.message_start_time;
  });
  for (const mcap::ChunkIndex& ci : chunks) {
    const RecordedSteps s = StepsBetween(r, ci.message_start_time, ci.message_end_time);
    if (!s.steps.empty()) first = s.steps.front().time_s;
    if (first) break;
  }
  std::sort(chunks.begin(), chunks.end(),
            [](const auto& a, const auto& b) { return a.message_end_time > b.message_end_time; });
  for (const mcap::ChunkIndex& ci : chunks) {
    const RecordedSteps s = StepsBetween(r, ci.message_start_time, ci.message_end_time);
    if (s.ended || !s.steps.empty()) last = s.end_time_s;
    if (last) break;
  }
  if (!first || !last)
    throw std::invalid_argument(file + ": no clock sample reachable through the chunk indexes " +
                                "(nothing to show)");
  return {*first, std::max(*first, *last)};
}

}  // namespace

ReplayView::ReplayView(const mission::Mission& m, const mcap::Reader& reader,
                       const std::string& file)
    : m_(m), reader_(reader), renderer_(RenderOptionsFor(m)), span_(SpanOf(reader, file)) {
  if (!render::JpegAvailable())
    throw std::runtime_error("swarm replay --serve: built without libturbojpeg (no JPEG frames)");
}

ReplayFrame ReplayView::At(double t_s) {
  const RecordedSteps rec =
      StepsBetween(reader_, Ns(std::max(0.0, t_s - kWindowS)), Ns(t_s + kSlackS));
  std::vector<server::AgentView> agents(m_.agents.count);
  std::vector<server::AgentDisplay> display(m_.agents.count);
  for (const missionlog::LoggedStep& st : rec.steps) {  // as the server's Ingest, then Decide
    for (const auto& p : st.poses) server::ApplyPose(p, agents);
    for (const auto& t : st.telemetry) server::ApplyTelemetry(t, agents);
    server::ShowAgents(agents, st.step, display);
  }
  ReplayFrame f;
  f.time_s = rec.steps.empty() ? t_s : rec.end_time_s;
  f.step = rec.steps.empty() ? 0 : rec.steps.back().step;
  const render::Image& img = renderer_.Render(server::BuildScene(m_, display, f.time_s, m_.name));
  f.jpeg = render::EncodeJpeg(img, kJpegQuality);
  server::UiAgents ui = server::UiAgentsOf(agents);
  f.agents = std::move(ui.list);
  f.agents_alive = ui.alive;
  return f;
}

}  // namespace swima::cli
