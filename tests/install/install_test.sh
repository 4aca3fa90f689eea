#!/usr/bin/env bash
# The installed tool, as a user gets it: `cmake --install` into a scratch prefix (a space in its
# path), then runs from an unrelated working directory. The data is found beside the binary, or
# through FICTEL_DATA_DIR; never in the source tree (the error names where it looked).
#   install_test.sh <build dir> prefix|data-dir|deb
set -euo pipefail
build=$1
what=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fictel install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/cwd"
cd "$tmp/cwd"  # no configs/ or models/ here, nor above

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# run_short <fictel> <out dir> [env...]: a 2 s reach; must succeed and write summary.json.
run_short() {
  local fictel=$1 out=$2
  "$fictel" run reach --quiet --out "$out" --set reach.duration=2 --set reach.push.start=0.5 \
    >"$tmp/stdout" 2>"$tmp/stderr" || fail "$fictel run reach: exit $? $(cat "$tmp/stderr")"
  [ -s "$out/summary.json" ] || fail "no $out/summary.json"
}

# expect_usage_error <needle> <command...>: exit 2 and a message holding <needle>.
expect_usage_error() {
  local needle=$1
  shift
  local code=0
  "$@" >"$tmp/stdout" 2>"$tmp/stderr" || code=$?
  [ "$code" -eq 2 ] || fail "$* exited $code, not 2: $(cat "$tmp/stderr")"
  grep -qF -- "$needle" "$tmp/stderr" || fail "$*: no '$needle' in: $(cat "$tmp/stderr")"
}

case $what in
  prefix)
    prefix="$tmp/pre fix"
    cmake --install "$build" --prefix "$prefix" >/dev/null
    for f in bin/fictel share/fictel/configs/gains.yaml share/fictel/configs/scenarios/reach.yaml \
      share/fictel/models/panda.xml share/fictel/models/scenes/contact.xml share/doc/fictel/LICENSE \
      share/fictel/web/index.html share/fictel/web/console.js; do
      [ -e "$prefix/$f" ] || fail "not installed: $f"
    done
    "$prefix/bin/fictel" --version | grep -q '^fictel ' || fail "--version"
    run_short "$prefix/bin/fictel" "$tmp/out"
    # The installed console serves its installed page (bash's /dev/tcp: no HTTP client needed).
    "$prefix/bin/fictel" console free-space --port 0 --duration 20 >"$tmp/console.out" 2>&1 &
    console_pid=$!
    for _ in $(seq 100); do grep -q '^console: ' "$tmp/console.out" && break; sleep 0.1; done
    port=$(sed -n 's|^console: http://127.0.0.1:\([0-9]*\)/$|\1|p' "$tmp/console.out")
    [ -n "$port" ] || fail "fictel console printed no URL: $(cat "$tmp/console.out")"
    exec 3<>"/dev/tcp/127.0.0.1/$port"
    printf 'GET /console.js HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n' >&3
    status=$(head -1 <&3 | tr -d '\r')
    exec 3<&-
    kill -INT "$console_pid"
    wait "$console_pid" || fail "fictel console exited $? after SIGINT"
    [ "$status" = "HTTP/1.1 200 OK" ] || fail "the installed console's page: $status"
    grep -qF "$prefix/share/fictel/models/panda.xml" "$tmp/out/config.yaml" ||
      fail "the run's model is not the installed one: $(grep model: "$tmp/out/config.yaml")"
    # Without its data the installed binary stops and says where it looked.
    mv "$prefix/share/fictel" "$tmp/moved"
    expect_usage_error "$prefix/share/fictel" "$prefix/bin/fictel" run reach --out "$tmp/out2"
    expect_usage_error "FICTEL_DATA_DIR" "$prefix/bin/fictel" run reach --out "$tmp/out2"
    [ ! -e "$tmp/out2" ] || fail "an output directory was written without data"
    ;;
  data-dir)
    prefix="$tmp/prefix"
    cmake --install "$build" --prefix "$prefix" >/dev/null
    # The data elsewhere, and the installed copy unusable: only FICTEL_DATA_DIR can be used.
    mv "$prefix/share/fictel" "$tmp/my data"
    FICTEL_DATA_DIR="$tmp/my data" run_short "$prefix/bin/fictel" "$tmp/out"
    grep -qF "$tmp/my data/models/panda.xml" "$tmp/out/config.yaml" || fail "not the FICTEL_DATA_DIR model"
    # A FICTEL_DATA_DIR without data is an error naming it, even where other data exists.
    FICTEL_DATA_DIR="$tmp/nowhere" expect_usage_error "FICTEL_DATA_DIR='$tmp/nowhere'" \
      "$build/fictel" run reach --out "$tmp/out2"
    ;;
  deb)
    command -v dpkg-deb >/dev/null || {
      echo "dpkg-deb not found: skipped"
      exit 77
    }
    (cd "$build" && cpack -G DEB -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1) ||
      fail "cpack -G DEB: $(cat "$tmp/cpack.log")"
    deb=$(ls "$tmp"/pkg/fictel_*.deb)
    [ "$(dpkg-deb -f "$deb" Package)" = fictel ] || fail "package name"
    depends=$(dpkg-deb -f "$deb" Depends)
    for dep in libmujoco2.2.2 libyaml-cpp0.7 gnuplot-nox; do
      grep -qF "$dep" <<<"$depends" || fail "Depends lacks $dep: $depends"
    done
    dpkg-deb -c "$deb" >"$tmp/contents"
    for f in ./usr/bin/fictel ./usr/share/fictel/configs/gains.yaml ./usr/share/fictel/models/panda.xml \
      ./usr/share/fictel/web/index.html; do
      grep -q " $f\$" "$tmp/contents" || fail "no $f in the package"
    done
    # Unpacked anywhere (not installed: that needs root), the package's binary runs.
    dpkg-deb -x "$deb" "$tmp/root"
    run_short "$tmp/root/usr/bin/fictel" "$tmp/out"
    ;;
  *) fail "unknown check '$what'" ;;
esac
echo "ok: $what"
