// How kgp writes its outputs: whole files or nothing, and interruptions that never leave a
// half-written file or a stray temporary behind.
//
// A regular file is written to a hidden temporary beside it (".NAME.tmp-PID") and renamed over
// it, so readers see the old file or the new one. SIGINT, SIGTERM and SIGHUP wait until the
// writes under way are done, then end the process as they would have. A temporary can only be
// left by SIGKILL or a crash; resuming a run removes such leftovers (RemoveTemporaryFiles), and
// nothing ever reads one as an output. A path that exists and is not a regular file (a FIFO, a
// device such as /dev/null or /dev/stdout, a symbolic link) is written straight through.
#ifndef KGP_CLI_FILE_OUTPUT_H
#define KGP_CLI_FILE_OUTPUT_H

#include <string>
#include <string_view>

namespace kgp::cli {

/// Writes `contents` to `path` as described above; false with `error` set ("cannot write
/// 'x': No space left on device") on failure, the old file then untouched.
bool WriteFileAtomic(const std::string& path, std::string_view contents, std::string* error);

/// True if `name` (a file name without folder) is one of WriteFileAtomic's temporaries.
bool IsTemporaryName(const std::string& name);
/// Removes the temporaries an interrupted kgp left in `folder` (not in its subfolders).
void RemoveTemporaryFiles(const std::string& folder);

/// Makes SIGINT, SIGTERM and SIGHUP wait for the writes under way (call once, early in main).
void InstallInterruptHandlers();

}  // namespace kgp::cli

#endif
