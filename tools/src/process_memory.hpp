#pragma once
// Peak resident set size of this process (VmHWM from /proc/self/status), bytes; 0 when unknown.
namespace inundate::tools {
double peak_rss_bytes();
}  // namespace inundate::tools
