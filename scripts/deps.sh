#!/usr/bin/env bash
# Installs the Debian 12 packages balancelab needs, if any is missing. Idempotent: when
# everything is installed it only checks (no network). Runs apt-get as root, or via sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ninja-build ccache clang-format
  libeigen3-dev libsqlite3-dev libssl-dev libpng-dev
  libgtest-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libsdl2-dev libimgui-dev libosmesa6-dev xvfb xauth
  fonts-dejavu-core libxtst-dev
  libcairo2-dev tesseract-ocr tesseract-ocr-eng
  libhdf5-dev libmatio-dev zlib1g-dev  # export --format hdf5 / mat (zlib: our own chunk deflate)
  python3 python3-pandas
  # the readers the export tests run (tests/app/export_readers_test.cpp); render --video
  python3-h5py python3-scipy octave r-base-core r-cran-hdf5r ffmpeg
  dpkg-dev file help2man man-db  # the Debian package (CPack), its man pages, their test
  slurm-wlm munge  # scripts/slurm and its test (tests/app/slurm_cli_test.cpp): a local Slurm
  chromium  # the report's test opens it in a real browser (tests/app/report_cli_test.cpp)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "balancelab: installing missing Debian packages: ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "balancelab: packages missing (${missing[*]}) and not root; install them or run as root" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
