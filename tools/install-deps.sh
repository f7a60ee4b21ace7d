#!/usr/bin/env bash
# Installs the Debian packages sgrl needs, only those missing. Needs root (or sudo).
set -euo pipefail
packages=(cmake make g++ libbox2d-dev libeigen3-dev libstb-dev libgtest-dev libgmock-dev
  libbenchmark-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libzstd-dev libtinyxml2-dev
  libssl-dev clang clang-format clang-tidy python3 libsdl2-dev pkg-config love xvfb xauth
  libcpp-httplib-dev chromium nodejs)
# The browser tests' npm (Debian's package; a nodejs from elsewhere may bring its own).
command -v npm >/dev/null 2>&1 || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing missing packages: ${missing[*]}"
sudo_cmd=""
if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
