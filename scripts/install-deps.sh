#!/usr/bin/env bash
# Installs what srlv needs to build, test and run, from Debian 12's packages. Run as root (or with
# sudo). Safe to run again: apt-get skips what is installed.
set -euo pipefail
packages=(
  build-essential cmake pkg-config clang-format
  libeigen3-dev libsundials-dev
  cyclonedds-dev cyclonedds-tools
  libprotobuf-dev protobuf-compiler
  libspdlog-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev
  libssl-dev  # libcrypto: SHA-256 of a campaign's config
  libgtest-dev libgmock-dev libbenchmark-dev libpagmo-dev
  gnuplot-nox python3
  chromium  # the browser test of srlv report (headless)
)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -eq 0 ]; then echo "install-deps: all packages present"; exit 0; fi
sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
