#!/usr/bin/env bash
# Installs, from Debian 12's archive, exactly what showme needs to build, test and run.
# Non-interactive and idempotent: packages already present are left as they are.
set -euo pipefail

packages=(
  build-essential cmake
  cyclonedds-dev cyclonedds-tools
  libopencv-dev libopencv-contrib-dev
  libcairo2-dev
  libeigen3-dev
  libompl-dev libfcl-dev liburdfdom-dev libqhull-dev
  # OMPL_LIBRARIES names these, but libompl-dev does not pull in their development links.
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # The visual report's test opens it in a headless browser, with a font to draw its text.
  chromium fonts-dejavu-core
  # The fuzz preset (deploy/fuzz.sh): Clang and its libFuzzer and sanitizer runtimes.
  clang libclang-rt-14-dev
  # deploy/security/make-test-pki.sh (and its test) make and sign the DDS Security documents.
  openssl
  # deploy/check-format.sh (CI) and deploy/tidy.sh: the layout of .clang-format, the checks of .clang-tidy.
  clang-format-14 clang-tidy-14
  # tests/interop: another vendor (Fast DDS and its IDL compiler) reads showme's topics and calls
  # the planner, so the IDL and the QoS stay readable beyond Cyclone.
  libfastrtps-dev fastddsgen
  # tests/planner: `showme export --mjcf`'s model is loaded by MuJoCo.
  libmujoco-dev
)

sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root or install sudo" >&2; exit 1; }
  sudo=(sudo)
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update
"${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
