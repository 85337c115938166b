#!/usr/bin/env bash
# Builds into OUT (default /tmp/swerve-avx512-trials) the two trial programs of
# docs/studies/2026-12-24-avx512.md, against a built tree (scripts/build.sh) of
# 209bcb8 or later:
#   micro2:  16 lanes stepped STEPS times by the AVX2 and AVX-512 kernels
#            (the product's), their last states side by side (STEPS=50000 ./micro2)
#   micro3:  32 lanes a step by AVX2, AVX-512, and each as a register pair
#            (register_pair.hpp here, with the product's batch_kernel.hpp
#            patched by batch_kernel-pair.patch to take a pair as its lane type)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../../.." && pwd)
out=${1:-/tmp/swerve-avx512-trials}
mkdir -p "$out/generator/sim"
cp "$root/generator/sim/batch_kernel.hpp" "$here/register_pair.hpp" "$out/generator/sim/"
patch -s -d "$out" -p1 < "$here/batch_kernel-pair.patch"
cd "$here"
F="-I$root -I/usr/include/hdf5/serial -isystem /usr/include/eigen3 -O3 -DNDEBUG -std=c++20 -Wno-uninitialized -Wno-maybe-uninitialized"
lib="$root/build/generator/libswerve_generator.a"
c++ -I"$out" $F -mavx512f -ffp-contract=off -c pair.cpp -o "$out/pair.o"
c++ -I"$out" $F -mavx2 -ffp-contract=off -c pair2.cpp -o "$out/pair2.o"
c++ $F micro3.cpp "$out/pair.o" "$out/pair2.o" "$lib" -ltbb -lfmt -o "$out/micro3"
c++ $F micro2.cpp "$lib" -ltbb -lfmt -o "$out/micro2"
echo "built $out/micro2 and $out/micro3"
