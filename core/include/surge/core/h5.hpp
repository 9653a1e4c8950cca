// A thin RAII layer over the HDF5 C API: files, groups, 1-D/2-D datasets and attributes.
// Only what the case, part and checkpoint files need; every failure is a RunError that
// names the file and the object.
//
// Every file Surge writes is built in memory (HDF5 core driver) and written in one go by
// save(): atomically (temporary + fsync + rename, core/staging.hpp) and with a checksum in
// its first 512 bytes (an HDF5 user block, which HDF5 and h5py skip):
//     "SURGE-H5 1\ncrc32 XXXXXXXX\nsize NNNN...\n"   (CRC-32 of every byte after the block)
// open_read() checks it before HDF5 sees a byte, so a damaged file is one error naming it,
// never wrong data, and HDF5 never parses a corrupt file. A full disk never leaves HDF5
// with a half-closed file (the cause of the exit-time crash in H5F__close_cb).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace surge::h5 {

// Owns one hid_t and closes it with the matching H5*close.
class Handle {
public:
    Handle() = default;
    Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept;
    ~Handle();
    hid_t id() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_ = -1;
    herr_t (*closer_)(hid_t) = nullptr;
};

class File {
public:
    // A new, empty file in memory; nothing reaches `path` until save().
    static File create(const std::string& path);
    // RunError naming the file when it is missing, not a Surge HDF5 file, truncated or
    // corrupt (checksum mismatch).
    static File open_read(const std::string& path);
    // The file checked as open_read does, loaded into memory and writable; save() writes it
    // back with a new checksum (tools and tests that change a file).
    static File open_update(const std::string& path);
    // Writes the file to its path, atomically and with the checksum header. OutputError
    // naming the file when the disk refuses (the previous file, if any, is kept).
    void save();
    const std::string& path() const { return path_; }
    hid_t id() const { return h_.id(); }

    bool has(const std::string& object) const;
    void create_group(const std::string& group);

    // Creates the dataset (or overwrites one of the same shape, in an open_update file).
    template <class T>
    void write(const std::string& name, const std::vector<T>& data, std::size_t cols = 1);
    template <class T>
    std::vector<T> read(const std::string& name, std::size_t expected_cols = 1) const;
    // Number of rows of a dataset (first dimension).
    std::size_t rows(const std::string& name) const;

    void set_attr(const std::string& object, const std::string& key, double v);
    void set_attr(const std::string& object, const std::string& key, long long v);
    void set_attr(const std::string& object, const std::string& key, const std::string& v);
    double attr_double(const std::string& object, const std::string& key) const;
    long long attr_int(const std::string& object, const std::string& key) const;
    std::string attr_string(const std::string& object, const std::string& key) const;
    bool has_attr(const std::string& object, const std::string& key) const;

    // The first dataset under `group` (recursively) of floating-point type holding a NaN or
    // an infinity, as "NAME row R"; empty when all are finite.
    std::string first_non_finite(const std::string& group) const;

private:
    File(Handle h, std::string path) : h_(std::move(h)), path_(std::move(path)) {}
    Handle h_;
    std::string path_;
};

// The checksum header: its size (the HDF5 user block) and the check open_read() makes,
// for tools that read a Surge HDF5 file by other means. RunError naming the file.
inline constexpr std::size_t kHeaderBytes = 512;
void verify_checksum(const std::string& path);

}  // namespace surge::h5
