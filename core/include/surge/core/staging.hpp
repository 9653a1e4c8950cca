// Outputs that are whole or absent: a file is written under a temporary name, flushed to
// the disk (fsync) and renamed into place only when every byte was written; a folder is
// built under a temporary name and renamed into place at the end. A failed write leaves
// the previous file (or nothing) and removes its temporary, so a full disk never leaves a
// truncated file under the final name.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace surge {

class StagingDir {
public:
    explicit StagingDir(const std::filesystem::path& target);
    ~StagingDir();  // removes the temporary folder unless commit() succeeded
    StagingDir(const StagingDir&) = delete;
    StagingDir& operator=(const StagingDir&) = delete;
    const std::filesystem::path& path() const { return tmp_; }
    // Replaces target with the staged folder (the old target is removed only after).
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path tmp_;
    bool committed_ = false;
};

// Writes `size` bytes to path atomically: PATH.tmp, fsync, rename, fsync of the folder.
// Throws OutputError naming path (and the errno text) when any step fails; the temporary
// is removed then and path keeps its previous content.
void write_file_atomic(const std::filesystem::path& path, const void* data, std::size_t size);
inline void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
    write_file_atomic(path, text.data(), text.size());
}

// An append-only log (CSV rows, run.log): each append() is written whole or not at all (a
// failed write is cut back to the previous length), and sync() makes it durable.
class AppendFile {
public:
    // keep_bytes < 0: create or truncate the file. keep_bytes >= 0: the file must exist and
    // hold at least that many bytes; it is cut back to exactly keep_bytes (a restart).
    AppendFile(const std::filesystem::path& path, long long keep_bytes);
    // Opens for appending as it is (no truncation), creating it when missing.
    static AppendFile open_existing(const std::filesystem::path& path);
    ~AppendFile();
    AppendFile(AppendFile&& o) noexcept;
    AppendFile(const AppendFile&) = delete;
    AppendFile& operator=(const AppendFile&) = delete;
    AppendFile& operator=(AppendFile&&) = delete;

    void append(const std::string& text);   // OutputError on failure (file unchanged)
    void sync();                            // fsync; OutputError on failure
    long long bytes() const { return bytes_; }
    const std::filesystem::path& path() const { return path_; }

private:
    AppendFile() = default;
    std::filesystem::path path_;
    int fd_ = -1;
    long long bytes_ = 0;
};

}  // namespace surge
