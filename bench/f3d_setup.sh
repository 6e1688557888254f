# The peers' set-up, sourced by the benchmarks that compare against f3d: f3d, Xvfb and xauth
# from Debian when they are missing (never in the tests' path), and one X server for the run.
missing=()
for p in f3d xvfb xauth; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if ((${#missing[@]})); then
  sudo_cmd=""
  [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# f3d renders with OpenGL under Xvfb, started once for the run and not counted against it.
startXvfb() {
  Xvfb :87 -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
  xvfbPid=$!
  export DISPLAY=:87
  sleep 1
}
stopXvfb() { kill "${xvfbPid:-}" 2>/dev/null || true; }
