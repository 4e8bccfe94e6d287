#pragma once
// Atomic replacement of files: write to a temporary file beside the target, flush, then rename, so that a
// failure never damages the file already on disk.
#include <functional>
#include <string>

namespace easel {

// Calls `write(tempPath)` and renames the result onto `path`. If `write` throws or the rename fails, the
// temporary file is removed, the original is untouched and std::runtime_error names the file and problem.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tempPath)>& write);

// Test hook: when set, the next atomic write fails after writing the temporary file (simulates a crash or
// a full disk at the worst moment).
void simulateAtomicWriteFailureOnce();

} // namespace easel
