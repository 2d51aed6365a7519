#!/usr/bin/env bash
# Installs the Debian 12 packages ArmRehab needs to build, run and test.
# Idempotent: asks apt only for packages that are missing. Runs apt-get as root,
# or through sudo when not root.
set -euo pipefail

BUILD_PACKAGES=(
  build-essential cmake ccache pkg-config git
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-tools-dev qt6-tools-dev-tools
  qt6-l10n-tools qt6-connectivity-dev qt6-serialport-dev libqt6opengl6-dev
  qt6-multimedia-dev
  libqt6sql6-sqlite libqt6sql6-psql libqt6svg6 qt6-translations-l10n fonts-dejavu-core
  libvtk9-dev libeigen3-dev libsqlite3-dev libsodium-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgl-dev libgl1-mesa-dri libglx-mesa0
)
TEST_PACKAGES=(
  xvfb xauth clang libclang-rt-14-dev postgresql
  poppler-utils
  lintian desktop-file-utils appstream groff-base man-db
)

want=("${BUILD_PACKAGES[@]}")
if [[ "${1:-}" == "--with-test-tools" ]]; then
  want+=("${TEST_PACKAGES[@]}")
  # The FHIR schema validator runs on Node.js with npm. A machine may already
  # have both from elsewhere (a nodejs that bundles npm conflicts with Debian's
  # npm): ask Debian only when either is missing.
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    want+=(nodejs npm)
  fi
fi

missing=()
for pkg in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  SUDO="sudo"
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
