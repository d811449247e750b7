#include "sarnwalk/reservoir/serialize.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "sarnwalk/common/error.h"
#include "sarnwalk/io/files.h"

namespace sarnwalk::reservoir {
namespace {

Sarn TrainedSarn() {
  SarnParams p;
  p.reservoir.seed = 12;
  Sarn sarn(p);
  sarn.reservoir.mutable_a()(3) = 1.2345678901234567;
  sarn.reservoir.SetTau(4, 13.0 / 3.0);
  Eigen::Vector3d d;
  for (int t = 0; t < 300; ++t) {
    d << std::sin(0.1 * t), std::cos(0.2 * t), 0.1;
    sarn.Train(std::sin(0.05 * t), d);
  }
  return sarn;
}

void ExpectContains(const std::string& text, const std::string& fragment) {
  try {
    DeserializeSarn(text, "m.sarn");
    FAIL() << "no error, expected: " << fragment;
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// recomputes the checksum line after an edit of the body.
std::string Reseal(std::string text) {
  const size_t pos = text.rfind("checksum ");
  text.resize(pos);
  // FNV-1a 64, as serialize.cc
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return text + "checksum " + buf + "\n";
}

TEST(SerializeTest, ExactRoundTrip) {
  Sarn a = TrainedSarn();
  const std::string text = SerializeSarn(a);
  EXPECT_EQ(text.rfind("sarnwalk-sarn 1\n", 0), 0u);
  Sarn b = DeserializeSarn(text);
  EXPECT_EQ(SerializeSarn(b), text);
  EXPECT_EQ(a.reservoir.w_rec(), b.reservoir.w_rec());
  EXPECT_EQ(a.reservoir.w_in(), b.reservoir.w_in());
  EXPECT_EQ(a.reservoir.a(), b.reservoir.a());
  EXPECT_EQ(a.reservoir.tau(), b.reservoir.tau());
  EXPECT_EQ(a.reservoir.leak(), b.reservoir.leak());
  EXPECT_EQ(a.reservoir.x(), b.reservoir.x());
  EXPECT_EQ(a.readout.weights(), b.readout.weights());
  EXPECT_EQ(a.readout.p_matrix(), b.readout.p_matrix());
  EXPECT_EQ(a.params.reservoir.seed, b.params.reservoir.seed);
  // continuing both gives bitwise equal results (a chunked run through a file)
  Eigen::Vector3d d(0.3, -0.1, 0.7);
  for (int t = 0; t < 50; ++t) {
    EXPECT_EQ(a.Train(0.01 * t, d), b.Train(0.01 * t, d));
  }
  EXPECT_EQ(a.Predict(0.2), b.Predict(0.2));
}

TEST(SerializeTest, RoundTripThroughFile) {
  Sarn a = TrainedSarn();
  const auto path = std::filesystem::temp_directory_path() / "sarnwalk_serialize_test.sarn";
  io::WriteFileAtomic(path, SerializeSarn(a));
  Sarn b = DeserializeSarn(io::ReadFile(path), path.string());
  EXPECT_EQ(a.readout.weights(), b.readout.weights());
  std::filesystem::remove(path);
}

TEST(SerializeTest, CorruptOrMismatchedFilesAreUserErrors) {
  const std::string text = SerializeSarn(TrainedSarn());
  ExpectContains("", "no final checksum");
  ExpectContains(text.substr(0, text.size() / 2), "no final checksum");
  std::string flipped = text;
  flipped[text.find("matrix reservoir.w_rec") + 40] ^= 1;
  ExpectContains(flipped, "checksum mismatch");
  ExpectContains(Reseal("hello 1\n" + text.substr(text.find('\n') + 1)), "not a sarnwalk model");
  ExpectContains(Reseal("sarnwalk-sarn 2\n" + text.substr(text.find('\n') + 1)),
                 "format version 2 is not supported");
  std::string units = text;
  units.replace(units.find("param reservoir.units 30"), 24, "param reservoir.units 31");
  ExpectContains(Reseal(units), "must be 31 x 1");
  std::string zero = text;
  zero.replace(zero.find("param reservoir.units 30"), 24, "param reservoir.units 0");
  ExpectContains(Reseal(zero), "units must be in [1, 100000], got 0");
  std::string unknown = text;
  unknown.insert(unknown.find("param outputs"), "param reservoir.colour 1\n");
  ExpectContains(Reseal(unknown), "unknown param reservoir.colour");
  std::string missing = text;
  const size_t at = missing.find("param rls.delta");
  missing.erase(at, missing.find('\n', at) - at + 1);
  ExpectContains(Reseal(missing), "missing param rls.delta");
  std::string bad_number = text;
  const size_t row = bad_number.find('\n', bad_number.find("vector reservoir.a ")) + 1;
  bad_number.insert(row, "zz");
  ExpectContains(Reseal(bad_number), "expected a hexadecimal floating-point number");
  // a matrix larger than the file could hold is refused before its memory is taken (1000000 x
  // 1000000 used to ask for 8 TB once the checksum was valid)
  std::string huge = text;
  const size_t header = huge.find("matrix reservoir.w_in ");
  huge.replace(header, huge.find('\n', header) - header, "matrix reservoir.w_in 1000000 1000000");
  ExpectContains(Reseal(huge), "1000000 x 1000000 values declared, more than the rest of the file");
}

TEST(SerializeTest, SarnBundlesReservoirAndReadout) {
  SarnParams p;
  EXPECT_EQ(p.reservoir.units, 30);
  EXPECT_EQ(p.reservoir.inputs, 1);
  EXPECT_EQ(p.outputs, 3);
  Sarn sarn(p);
  EXPECT_EQ(sarn.readout.inputs(), 30);
  EXPECT_EQ(sarn.readout.outputs(), 3);
  EXPECT_EQ(sarn.Predict(0.5), Eigen::Vector3d::Zero());  // W^out(0) = 0
  p.outputs = 0;
  EXPECT_THROW(Sarn{p}, UserError);
}

}  // namespace
}  // namespace sarnwalk::reservoir
