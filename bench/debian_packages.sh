# Sourced by the benchmarks that compare against a peer: installs the Debian packages named
# that are missing (the benchmark's own set-up, never the tests' path).
installMissing() {
  local missing=() p sudo_cmd=""
  for p in "$@"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
  ((${#missing[@]})) || return 0
  [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}
