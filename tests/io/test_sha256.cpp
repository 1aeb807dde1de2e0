// Tests plugin/src/io/sha256.cpp: FIPS 180-2's test vectors, and a file read in blocks gives the
// digest of its whole content.
#include "castor/io/sha256.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "castor/core/errors.hpp"

using namespace castor;

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(io::sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(io::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(io::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(io::sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, AFileIsDigestedWholeAcrossBlocks) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("castor_sha_" + std::to_string(getpid()));
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += static_cast<char>((i * 7919) % 251);  // 3 blocks and a part, not periodic in 64 kB
  std::ofstream(p, std::ios::binary) << bytes;
  const io::FileDigest d = io::digestFile(p.string());
  EXPECT_EQ(d.bytes, bytes.size());
  EXPECT_EQ(d.sha256, io::sha256Hex(bytes));
  std::filesystem::remove(p);
  try {
    io::digestFile(p.string());
    FAIL() << "a missing file was digested";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}
