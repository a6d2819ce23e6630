// LibTorch thread policy: one intra-op thread by default (two threads on this class of machine
// run small steps many times slower because of OpenMP spinning); `--threads` raises it. The same
// count is given to OpenBLAS's own thread pool when OpenBLAS is the BLAS in use.
#pragma once

namespace mdn {

void set_torch_threads(int threads);

}  // namespace mdn
