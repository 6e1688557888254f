# The peers' set-up, sourced by the benchmarks that compare against f3d: f3d, Xvfb and xauth
# from Debian when they are missing (never in the tests' path), and one X server for the run.
source bench/debian_packages.sh
installMissing f3d xvfb xauth

# f3d renders with OpenGL under Xvfb, started once for the run and not counted against it.
startXvfb() {
  Xvfb :87 -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
  xvfbPid=$!
  export DISPLAY=:87
  sleep 1
}
stopXvfb() { kill "${xvfbPid:-}" 2>/dev/null || true; }
