#!/bin/bash
# Runs lintian (Debian 12's) on .deb packages, installing it if missing. Every tag of
# severity warning or error fails: each is either fixed or overridden, with its reason, in
# deploy/debian/<component>/lintian-overrides (shipped as /usr/share/lintian/overrides/<pkg>).
# usage: deploy/lint-debs.sh DEB...
# Exit status: 0 clean, 1 lintian found errors or warnings, 77 lintian can't be installed.
set -euo pipefail
(( $# > 0 )) || { echo "usage: $0 DEB..." >&2; exit 2; }
if ! command -v lintian >/dev/null; then
  echo "lint-debs: installing lintian"
  as_root=()
  (( EUID == 0 )) || as_root=(sudo)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends lintian \
    >/dev/null || { echo "lint-debs: SKIPPED: lintian is missing and can't be installed"; exit 77; }
fi
# Info tags are shown too (advice, not failures); overridden tags are not. Warnings and errors fail.
lintian --display-info --fail-on error,warning "$@"
