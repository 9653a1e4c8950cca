#include "surge/core/h5.hpp"

#include "surge/core/case_model.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/h5_checksum.hpp"
#include "surge/core/staging.hpp"

#include <zlib.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>

namespace surge::h5 {
namespace {

// HDF5 prints its own error stack to stderr by default; we report errors ourselves.
void silence_hdf5() {
    static std::once_flag once;
    std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

template <class T>
hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> hid_t native_type<std::uint16_t>() { return H5T_NATIVE_UINT16; }
template <> hid_t native_type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native_type<ParticleType>() { return H5T_NATIVE_UINT8; }

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw RunError(file + ": " + what);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
    if (this != &o) {
        if (id_ >= 0 && closer_) closer_(id_);
        id_ = o.id_;
        closer_ = o.closer_;
        o.id_ = -1;
    }
    return *this;
}

Handle::~Handle() {
    if (id_ >= 0 && closer_) closer_(id_);
}

namespace {
constexpr char kMagic[] = "SURGE-H5 1\n";
constexpr char kHdf5Signature[] = "\x89HDF\r\n\x1a\n";

// In-memory files are told apart by name: HDF5 treats two open files of one name as one.
std::string memory_name(const std::string& path) {
    static std::atomic<unsigned long> counter{0};
    return "surge-memory-" + std::to_string(counter++) + ":" + path;
}

Handle core_fapl() {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    // Grown 1 MiB at a time; never written by HDF5 itself (no backing store).
    H5Pset_fapl_core(fapl.id(), 1 << 20, false);
    return fapl;
}

std::string header_text(std::uint32_t crc, unsigned long long size) {
    char buf[kHeaderBytes];
    std::snprintf(buf, sizeof buf,
                  "%scrc32 %08x\nsize %020llu\n"
                  "The HDF5 file starts at byte 512 (user block). Surge checks the CRC-32 of the "
                  "bytes after this block before reading it (docs/file_formats.md).\n",
                  kMagic, static_cast<unsigned>(crc), size);
    return buf;
}

std::uint32_t crc_of(const unsigned char* p, std::size_t n, std::uint32_t crc = 0) {
    if (crc == 0) crc = static_cast<std::uint32_t>(crc32_z(0L, Z_NULL, 0));
    return static_cast<std::uint32_t>(crc32_z(crc, p, n));
}

// Reads the whole file when `image` is given, else streams it through the CRC.
void check_file(const std::string& path, std::vector<unsigned char>* image) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open (missing or unreadable)");
    std::vector<unsigned char> head(kHeaderBytes, 0);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    const bool ours = got >= sizeof kMagic - 1 && std::memcmp(head.data(), kMagic, sizeof kMagic - 1) == 0;
    if (!ours) {
        if (got >= 8 && std::memcmp(head.data(), kHdf5Signature, 8) == 0)
            fail(path, "an HDF5 file without Surge's checksum header (written by another program "
                       "or by a Surge before 0.2); regenerate it with this surge");
        fail(path, "not an HDF5 file written by Surge");
    }
    if (got < kHeaderBytes) fail(path, "truncated (shorter than its 512-byte header): the file is corrupt");
    unsigned crc_expected = 0;
    unsigned long long size_expected = 0;
    head.back() = 0;
    if (std::sscanf(reinterpret_cast<const char*>(head.data()) + sizeof kMagic - 1,
                    "crc32 %8x\nsize %20llu\n", &crc_expected, &size_expected) != 2 ||
        header_text(crc_expected, size_expected).compare(
            0, std::string::npos, reinterpret_cast<const char*>(head.data()),
            header_text(crc_expected, size_expected).size()) != 0)
        fail(path, "damaged checksum header: the file is corrupt");
    if (image) image->assign(head.begin(), head.end());
    std::uint32_t crc = 0;
    unsigned long long size = 0;
    std::vector<unsigned char> buf(1 << 20);
    while (in) {
        in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
        const std::size_t n = static_cast<std::size_t>(in.gcount());
        if (n == 0) break;
        crc = crc_of(buf.data(), n, crc);
        size += n;
        if (image) image->insert(image->end(), buf.begin(), buf.begin() + static_cast<long>(n));
        if (size > size_expected) break;
    }
    if (size != size_expected)
        fail(path, "truncated or extended (" + std::to_string(size + kHeaderBytes) +
                       " bytes, its header says " + std::to_string(size_expected + kHeaderBytes) +
                       "): the file is corrupt");
    if (crc != crc_expected)
        fail(path, "checksum mismatch: the file is corrupt (damaged, or changed after Surge wrote it)");
}
}  // namespace

void verify_checksum(const std::string& path) { check_file(path, nullptr); }

std::string checksum_header(const unsigned char* body, std::size_t size) {
    return header_text(crc_of(body, size), static_cast<unsigned long long>(size));
}

File File::create(const std::string& path) {
    silence_hdf5();
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    H5Pset_userblock(fcpl.id(), kHeaderBytes);
    Handle fapl = core_fapl();
    hid_t id = H5Fcreate(memory_name(path).c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id());
    if (id < 0) fail(path, "cannot create HDF5 file (in memory)");
    return File(Handle(id, H5Fclose), path);
}

File File::open_read(const std::string& path) {
    silence_hdf5();
    check_file(path, nullptr);
    hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) fail(path, "cannot open HDF5 file (corrupt?)");
    return File(Handle(id, H5Fclose), path);
}

File File::open_update(const std::string& path) {
    silence_hdf5();
    std::vector<unsigned char> image;
    check_file(path, &image);
    Handle fapl = core_fapl();
    // HDF5 takes the image without the user block (as H5Fget_file_image gives it).
    if (H5Pset_file_image(fapl.id(), image.data() + kHeaderBytes, image.size() - kHeaderBytes) < 0)
        fail(path, "cannot load into memory");
    hid_t id = H5Fopen(memory_name(path).c_str(), H5F_ACC_RDWR, fapl.id());
    if (id < 0) fail(path, "cannot open HDF5 file (corrupt?)");
    return File(Handle(id, H5Fclose), path);
}

void File::save() {
    // The image HDF5 gives is the file after its user block: the header goes in front.
    if (H5Fflush(id(), H5F_SCOPE_LOCAL) < 0) fail(path_, "cannot finish the file (in memory)");
    const ssize_t n = H5Fget_file_image(id(), nullptr, 0);
    if (n <= 0) fail(path_, "cannot finish the file (in memory)");
    std::vector<unsigned char> file(kHeaderBytes + static_cast<std::size_t>(n), 0);
    unsigned char* image = file.data() + kHeaderBytes;
    if (H5Fget_file_image(id(), image, static_cast<std::size_t>(n)) != n)
        fail(path_, "cannot finish the file (in memory)");
    const std::string head = checksum_header(image, static_cast<std::size_t>(n));
    std::memcpy(file.data(), head.data(), head.size());
    write_file_atomic(path_, file.data(), file.size());
}

bool File::has(const std::string& object) const {
    // Check each level so that a missing parent is not an error.
    std::size_t pos = 0;
    while (true) {
        pos = object.find('/', pos + 1);
        std::string part = object.substr(0, pos);
        if (part.empty() || part == "/") {
            if (pos == std::string::npos) return true;
            continue;
        }
        if (H5Lexists(id(), part.c_str(), H5P_DEFAULT) <= 0) return false;
        if (pos == std::string::npos) return true;
    }
}

void File::create_group(const std::string& group) {
    if (has(group)) return;
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_obj_track_times(gcpl.id(), false);
    Handle g(H5Gcreate2(id(), group.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(path_, "cannot create group " + group);
}

template <class T>
void File::write(const std::string& name, const std::vector<T>& data, std::size_t cols) {
    hsize_t dims[2] = {cols ? data.size() / cols : 0, cols};
    int rank = cols == 1 ? 1 : 2;
    if (H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0) {
        Handle set(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
        Handle space(H5Dget_space(set.id()), H5Sclose);
        hsize_t have[2] = {0, 1};
        if (H5Sget_simple_extent_ndims(space.id()) != rank ||
            H5Sget_simple_extent_dims(space.id(), have, nullptr) < 0 || have[0] != dims[0] ||
            (rank == 2 && have[1] != dims[1]))
            fail(path_, "cannot overwrite dataset " + name + " with data of another shape");
        if (!data.empty() &&
            H5Dwrite(set.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
            fail(path_, "cannot write dataset " + name);
        return;
    }
    Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    // No creation timestamps: the same data must give the same bytes (restart identity).
    H5Pset_obj_track_times(dcpl.id(), false);
    Handle set(H5Dcreate2(id(), name.c_str(), native_type<T>(), space.id(), H5P_DEFAULT,
                          dcpl.id(), H5P_DEFAULT),
               H5Dclose);
    if (!set.valid()) fail(path_, "cannot create dataset " + name);
    if (!data.empty() &&
        H5Dwrite(set.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        fail(path_, "cannot write dataset " + name);
}

std::size_t File::rows(const std::string& name) const {
    Handle set(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail(path_, "missing dataset " + name);
    Handle space(H5Dget_space(set.id()), H5Sclose);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.id(), dims, nullptr);
    return static_cast<std::size_t>(dims[0]);
}

template <class T>
std::vector<T> File::read(const std::string& name, std::size_t expected_cols) const {
    Handle set(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail(path_, "missing dataset " + name);
    Handle space(H5Dget_space(set.id()), H5Sclose);
    int rank = H5Sget_simple_extent_ndims(space.id());
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2) fail(path_, "dataset " + name + " has unexpected rank");
    H5Sget_simple_extent_dims(space.id(), dims, nullptr);
    std::size_t cols = rank == 2 ? dims[1] : 1;
    if (cols != expected_cols)
        fail(path_, "dataset " + name + " has " + std::to_string(cols) + " columns, expected " +
                        std::to_string(expected_cols));
    std::vector<T> out(static_cast<std::size_t>(dims[0]) * cols);
    if (!out.empty() &&
        H5Dread(set.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        fail(path_, "cannot read dataset " + name);
    return out;
}

#define SURGE_H5_INSTANTIATE(T)                                                          \
    template void File::write<T>(const std::string&, const std::vector<T>&, std::size_t); \
    template std::vector<T> File::read<T>(const std::string&, std::size_t) const;
SURGE_H5_INSTANTIATE(double)
SURGE_H5_INSTANTIATE(float)
SURGE_H5_INSTANTIATE(std::uint8_t)
SURGE_H5_INSTANTIATE(std::uint16_t)
SURGE_H5_INSTANTIATE(std::uint32_t)
SURGE_H5_INSTANTIATE(std::int32_t)
SURGE_H5_INSTANTIATE(std::uint64_t)
SURGE_H5_INSTANTIATE(std::int64_t)
SURGE_H5_INSTANTIATE(ParticleType)
#undef SURGE_H5_INSTANTIATE

namespace {
Handle open_object(const File& f, const std::string& object) {
    hid_t o = H5Oopen(f.id(), object.c_str(), H5P_DEFAULT);
    if (o < 0) fail(f.path(), "missing object " + object);
    return Handle(o, H5Oclose);
}

void write_attr(const File& f, const std::string& object, const std::string& key, hid_t type,
                const void* value) {
    Handle obj = open_object(f, object);
    if (H5Aexists(obj.id(), key.c_str()) > 0) H5Adelete(obj.id(), key.c_str());
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(obj.id(), key.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    if (!a.valid() || H5Awrite(a.id(), type, value) < 0)
        fail(f.path(), "cannot write attribute " + object + "@" + key);
}

Handle open_attr(const File& f, const std::string& object, const std::string& key) {
    Handle obj = open_object(f, object);
    if (H5Aexists(obj.id(), key.c_str()) <= 0)
        fail(f.path(), "missing attribute " + object + "@" + key);
    return Handle(H5Aopen(obj.id(), key.c_str(), H5P_DEFAULT), H5Aclose);
}
}  // namespace

void File::set_attr(const std::string& object, const std::string& key, double v) {
    write_attr(*this, object, key, H5T_NATIVE_DOUBLE, &v);
}
void File::set_attr(const std::string& object, const std::string& key, long long v) {
    write_attr(*this, object, key, H5T_NATIVE_LLONG, &v);
}
void File::set_attr(const std::string& object, const std::string& key, const std::string& v) {
    // Variable-length UTF-8 string: h5py returns it as str.
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.id(), H5T_VARIABLE);
    H5Tset_cset(type.id(), H5T_CSET_UTF8);
    const char* p = v.c_str();
    write_attr(*this, object, key, type.id(), &p);
}

bool File::has_attr(const std::string& object, const std::string& key) const {
    if (!has(object)) return false;
    Handle obj = open_object(*this, object);
    return H5Aexists(obj.id(), key.c_str()) > 0;
}

double File::attr_double(const std::string& object, const std::string& key) const {
    Handle a = open_attr(*this, object, key);
    double v = 0;
    if (H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v) < 0)
        fail(path_, "cannot read attribute " + object + "@" + key);
    return v;
}

long long File::attr_int(const std::string& object, const std::string& key) const {
    Handle a = open_attr(*this, object, key);
    long long v = 0;
    if (H5Aread(a.id(), H5T_NATIVE_LLONG, &v) < 0)
        fail(path_, "cannot read attribute " + object + "@" + key);
    return v;
}

std::string File::attr_string(const std::string& object, const std::string& key) const {
    Handle a = open_attr(*this, object, key);
    Handle ftype(H5Aget_type(a.id()), H5Tclose);
    if (H5Tget_class(ftype.id()) != H5T_STRING)
        fail(path_, "attribute " + object + "@" + key + " is not a string");
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.id(), H5T_VARIABLE);
    H5Tset_cset(type.id(), H5T_CSET_UTF8);
    char* p = nullptr;
    if (H5Tis_variable_str(ftype.id()) <= 0)
        fail(path_, "attribute " + object + "@" + key + " is not a variable-length string");
    if (H5Aread(a.id(), type.id(), &p) < 0)
        fail(path_, "cannot read attribute " + object + "@" + key);
    std::string s = p ? p : "";
    Handle space(H5Aget_space(a.id()), H5Sclose);
    H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, &p);
    return s;
}

namespace {
struct NonFiniteSearch {
    std::string found;
};

herr_t visit_dataset(hid_t root, const char* name, const H5L_info_t*, void* op) {
    auto* search = static_cast<NonFiniteSearch*>(op);
    Handle obj(H5Oopen(root, name, H5P_DEFAULT), H5Oclose);
    if (!obj.valid() || H5Iget_type(obj.id()) != H5I_DATASET) return 0;
    Handle set(H5Dopen2(root, name, H5P_DEFAULT), H5Dclose);
    Handle type(H5Dget_type(set.id()), H5Tclose);
    if (!set.valid() || H5Tget_class(type.id()) != H5T_FLOAT) return 0;
    Handle space(H5Dget_space(set.id()), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.id());
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_dims(space.id(), dims, nullptr);
    const std::size_t cols = rank == 2 ? static_cast<std::size_t>(dims[1]) : 1;
    std::vector<double> v(static_cast<std::size_t>(n > 0 ? n : 0));
    if (v.empty()) return 0;
    if (H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
        search->found = std::string(name) + " (unreadable)";
        return 1;
    }
    for (std::size_t k = 0; k < v.size(); ++k)
        if (!std::isfinite(v[k])) {
            search->found = std::string(name) + " row " + std::to_string(k / cols);
            return 1;
        }
    return 0;
}
}  // namespace

std::string File::first_non_finite(const std::string& group) const {
    if (!has(group)) return {};
    Handle g(H5Gopen2(id(), group.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) return {};
    NonFiniteSearch search;
    H5Lvisit(g.id(), H5_INDEX_NAME, H5_ITER_INC, visit_dataset, &search);
    if (search.found.empty()) return {};
    return (group == "/" ? "/" : group + "/") + search.found;
}

}  // namespace surge::h5
