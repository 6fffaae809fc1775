#pragma once
// The memory roofline of this machine, for benchmarks to quote a kernel's
// bandwidth against: STREAM triad a = b + s c over the OpenMP threads, arrays far
// larger than the caches, best of a few sweeps, STREAM's byte count (24 B per
// element, write-allocate not counted). Measured once per process, on first use.
namespace cytosol::bench {
double stream_triad_gbs();
}
