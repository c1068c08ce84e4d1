#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# With BIIMAPS_STATIC_XERCES (cmake/xerces.cmake) the executables link
# Debian's libxerces-c.a and neither libcurl nor what libcurl pulls in
# (gnutls, nettle, krb5, ldap, ...): no such NEEDED entry, none in what
# ldd lists, and a lint,
# which initializes xerces and validates, loads none of them
# (docs/performance.md, "Start-up"; compiler/curl_on_demand.h).
#   static_xerces_test.sh SOURCE_DIR BUILD_DIR STATIC(ON|OFF)
set -euo pipefail
src=$1
build=$2
static=$3
fail() { echo "static xerces test: $*" >&2; exit 1; }
case "$static" in
  ON | on | 1 | TRUE | true) ;;
  *) echo "SKIPPED: built with BIIMAPS_STATIC_XERCES=$static (the shared xerces-c links libcurl)"
     exit 77 ;;
esac
network='^lib(curl|gnutls|nettle|hogweed|gmp|gssapi_krb5|krb5|k5crypto|ldap|lber|sasl2|ssh2|rtmp|psl|idn2|nghttp2|brotli)'

for exe in biimaps biimaps-lint biimaps-compile; do
  [ -x "$build/cli/$exe" ] || fail "no $build/cli/$exe"
  needed=$(objdump -p "$build/cli/$exe" | awk '$1 == "NEEDED" {print $2}')
  [ -n "$needed" ] || fail "$exe: no NEEDED entries read"
  if grep -E "$network" <<<"$needed"; then fail "$exe links the libraries above"; fi
  grep -q '^libxerces-c' <<<"$needed" && fail "$exe links the shared xerces-c"
  # The ICU that the archive needs is there.
  grep -q '^libicuuc' <<<"$needed" || fail "$exe does not link libicuuc: $needed"
  # Nor does any library it links pull them in.
  closure=$(ldd "$build/cli/$exe" | awk '{print $1}')
  if grep -E "$network" <<<"$closure"; then fail "$exe loads the libraries above"; fi
done

bin=$build/cli/biimaps
loaded=$(LD_DEBUG=files "$bin" lint "$src/plans/loch-earn.xml" 2>&1 >/dev/null)
grep -q 'file=libicuuc' <<<"$loaded" || fail "LD_DEBUG=files shows no library loaded: $loaded"
if grep -E "file=lib(curl|gnutls|nettle|krb5|ldap)" <<<"$loaded"; then
  fail "lint loaded the libraries above"
fi
echo "static xerces test: ok"
