#!/usr/bin/env bash
# Installs the Debian packages tebvs builds with (only those missing). Needs root or sudo.
set -euo pipefail
packages=(build-essential cmake ninja-build python3 libceres-dev libeigen3-dev libgoogle-glog-dev
          libgflags-dev libfcl-dev libccd-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
          libyaml-cpp-dev parallel doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "tebvs: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
