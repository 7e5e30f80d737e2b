#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Install gaitdyn into a temporary prefix, then build and run a project
# outside the tree against it, through CMake's find_package and pkg-config.
set -eu
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/examples/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
LD_LIBRARY_PATH="$tmp/prefix/lib" "$tmp/consumer/consumer"
"$tmp/consumer/consumer_static"
LD_LIBRARY_PATH="$tmp/prefix/lib" "$tmp/consumer/consumer_report"
# pkg-config path
PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" cc -std=c11 "$src/examples/consumer/main.c" -o "$tmp/pc" \
  $(PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --cflags --libs gaitdyn) -lm
LD_LIBRARY_PATH="$tmp/prefix/lib" "$tmp/pc"
PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" cc -std=c11 "$src/examples/consumer/report.c" -o "$tmp/pcr" \
  $(PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --cflags --libs gaitdyn-report)
LD_LIBRARY_PATH="$tmp/prefix/lib" "$tmp/pcr"
echo "install: headers, libraries (gaitdyn, gaitdyn-report), CMake package and pkg-config files work"
