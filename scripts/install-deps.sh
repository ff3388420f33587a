#!/usr/bin/env bash
# Installs every build and test dependency from Debian 12 packages
# (clang-14 and its runtime libraries for the libFuzzer targets, scripts/fuzz.sh).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ccache pkg-config python3 \
  libceres-dev libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev \
  nlohmann-json3-dev libcurl4-openssl-dev libcli11-dev libcairo2-dev \
  libgtest-dev libgmock-dev libbenchmark-dev chromium \
  clang-14 libclang-rt-14-dev
