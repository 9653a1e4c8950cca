// The checksum header in front of every HDF5 file Surge writes (h5.hpp, docs/file_formats.md),
// for code that builds a file's bytes by other means: the fuzz targets seal a mutated body
// with it so that the HDF5 readers behind the check see the mutation.
#pragma once

#include <cstddef>
#include <string>

namespace surge::h5 {

// The text of the header for these body bytes (the file after its 512-byte user block);
// the rest of the block is zeros.
std::string checksum_header(const unsigned char* body, std::size_t size);

}  // namespace surge::h5
