#pragma once

namespace pcl_grasp
{
/** The calling thread's T for Site, made on first use and kept until the thread ends: scratch that
 * a function reuses from call to call, so that its pages are not faulted in afresh every time.
 * Site is a type of the caller's own (a local struct), so that each use site has its own buffer.
 *
 * Looked up through a call that is not inlined: a thread_local named directly in a shared library
 * costs a __tls_get_addr call at every use inside a loop, since GCC recomputes its address rather
 * than keep it in a register; the reference returned here stays in one. */
template <typename T, typename Site>
__attribute__((noinline)) T&
threadBuffer()
{
  static thread_local T buffer;
  return buffer;
}

}  // namespace pcl_grasp
