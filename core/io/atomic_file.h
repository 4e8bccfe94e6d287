#pragma once
// Atomic replacement of files: write to a temporary file beside the target (".NAME.tmp-PID-N"), fsync it,
// rename it onto the target and fsync the folder, so that a failure or a kill never leaves a damaged file
// and the new name survives a power cut. Temporaries that a killed process left behind (their PID no longer
// runs) are removed by the next atomic write beside them.
#include <functional>
#include <string>

namespace easel {

// Calls `write(tempPath)` and renames the result onto `path`. If `write` throws or the rename fails, the
// temporary file is removed, the original is untouched and std::runtime_error names the file and problem.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tempPath)>& write);

// Removes ".NAME.tmp-PID[-N]" files beside `path` whose process no longer runs. Returns how many.
size_t sweepStaleTemporaries(const std::string& path);

// fsync of a file and of a folder (after a rename in it); errors are ignored (best effort).
void syncFile(const std::string& path);
void syncDirectory(const std::string& dir);

// Test hook: when set, the next atomic write fails after writing the temporary file (simulates a crash or
// a full disk at the worst moment).
void simulateAtomicWriteFailureOnce();

} // namespace easel
