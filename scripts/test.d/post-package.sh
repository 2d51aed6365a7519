# Builds the Debian package from the dev build, checks it the way Debian does
# (lintian, desktop-file-validate, appstreamcli), installs it with apt-get,
# runs the installed files from a clean directory (armrehab-cli --version, a
# simulated session reconstructed, the application's offscreen self-start) and
# removes it again. Sourced by scripts/test.sh after a green ctest run.
set -euo pipefail
pkg_dir="$PWD/build/dev/package"
rm -rf "$pkg_dir" && mkdir -p "$pkg_dir"
cmake --build build/dev --target armrehab_package_docs >/dev/null
( cd build/dev && cpack -G DEB -B "$pkg_dir" >"$pkg_dir/cpack.log" 2>&1 ) ||
  { cat "$pkg_dir/cpack.log"; echo "post-package: cpack failed"; exit 1; }
deb=$(ls "$pkg_dir"/armrehab_*.deb)
echo "post-package: built $(basename "$deb") ($(du -h "$deb" | cut -f1))"

# lintian: no error (warnings and info are reported, not fatal).
lintian --tag-display-limit 0 --fail-on error "$deb" | tee "$pkg_dir/lintian.log" ||
  { echo "post-package: lintian reports errors"; exit 1; }

# The desktop entry and the AppStream metadata as installed.
x="$pkg_dir/extract"
dpkg-deb -x "$deb" "$x"
desktop-file-validate "$x/usr/share/applications/org.armrehab.ArmRehab.desktop"
appstreamcli validate --no-net --explain "$x/usr/share/metainfo/org.armrehab.ArmRehab.metainfo.xml"

SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
# Install with apt (dependencies from the Debian archive), run, remove.
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$deb" >"$pkg_dir/apt.log" 2>&1 ||
  { cat "$pkg_dir/apt.log"; echo "post-package: apt-get install failed"; exit 1; }
# Post hooks run in a subshell of test.sh: remove the package on any exit of it.
trap '$SUDO env DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq armrehab >/dev/null 2>&1 || true' EXIT
run_dir=$(mktemp -d)
scenario="$PWD/tests/cli/data/simulate_short.json"
(
  cd "$run_dir"
  export HOME="$run_dir/home" XDG_DATA_HOME="$run_dir/home/.local/share" XDG_CONFIG_HOME="$run_dir/home/.config"
  mkdir -p "$HOME"
  v=$(/usr/bin/armrehab-cli --version)
  [[ "$v" == "armrehab-cli "* ]] || { echo "post-package: unexpected version line '$v'"; exit 1; }
  /usr/bin/armrehab-cli simulate "$scenario" --out sim --truth truth.csv >/dev/null
  /usr/bin/armrehab-cli reconstruct sim --out joints.csv >/dev/null
  rows=$(($(wc -l <joints.csv) - 1))
  [[ $rows -gt 500 ]] || { echo "post-package: reconstruct wrote $rows rows, expected > 500"; exit 1; }
  QT_QPA_PLATFORM=offscreen /usr/bin/armrehab --quit-after 1500 >app.log 2>&1 ||
    { cat app.log; echo "post-package: the installed application did not start and quit cleanly"; exit 1; }
  [[ -x /usr/bin/armrehab-shimmer-emu && -x /usr/bin/armrehab-robot-sim ]]
  echo "post-package: installed package runs ($v; reconstruct $rows rows; offscreen start ok)"
)
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq armrehab >/dev/null 2>&1
! dpkg-query -W -f='${Status}' armrehab 2>/dev/null | grep -q "install ok installed"
rm -rf "$run_dir"
echo "post-package: ok (lintian, desktop-file-validate, appstreamcli, install, run, remove)"
