#!/usr/bin/env bash
# Installs what activa needs from Debian 12 packages. Idempotent: installs only what is missing.
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  libyaml-cpp-dev          # behaviour, scenario, motion and config files
  libeigen3-dev            # kinematics and camera geometry
  libopencv-imgproc-dev libopencv-imgcodecs-dev  # rendering, colour conversion, PNG replay frames
  liblua5.4-dev            # transition guards and modulation expressions
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libvalijson-dev  # JSON Schema validation of behaviour files
  libcli11-dev             # command line of build/activa
  libcpp-httplib-dev       # the Manager's HTTP server and the client of activa push / status
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
