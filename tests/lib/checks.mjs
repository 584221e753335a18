// The assertions of the Node tests: check() counts and prints each failure; finish() prints the
// closing "N passed, N failed" line and exits 0 only when nothing failed.
let failures = 0, checks = 0;

export function check(ok, what) {
  checks++;
  if (!ok) { failures++; console.log(`FAIL: ${what}`); }
}

export function finish() {
  console.log(`${checks - failures} passed, ${failures} failed`);
  process.exit(failures === 0 ? 0 : 1);
}
