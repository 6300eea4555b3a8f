#pragma once
// The one way both programs open a config or data file for reading. A path that names a
// directory, FIFO, socket or device node is refused by its kind (a directory used to read as an
// empty file, a FIFO would block the reader, /dev/zero would never end), and so is a file over
// its reader's cap, before any of it is read: every reader states how big its file may be.
#include <cstddef>
#include <string>
#include <string_view>

#include "control/util/result.h"
#include "control/util/source_error.h"

namespace hatchlight::util {

// The whole file, at most `max_bytes` of it, or a SourceError at line 0 naming the path:
//   "PATH: is a directory, not a file", "PATH: No such file or directory",
//   "PATH: 301 MB; at most 16 MB for a timeline" (`what` names the kind of file).
control::Result<std::string, SourceError> read_input_file(const std::string& path,
                                                          std::size_t max_bytes,
                                                          std::string_view what);

// "301 MB", "1.5 MB", "900 bytes": a size as the errors above write it (1 MB = 10^6 bytes).
std::string describe_size(unsigned long long bytes);

}  // namespace hatchlight::util
