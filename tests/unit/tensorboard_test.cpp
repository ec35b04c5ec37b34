// The TensorBoard event file's pieces against values worked out from the format's
// description; the whole file is read back by Google's protobuf runtime in
// tests/python/test_tensorboard.py.
#include "outputs/tensorboard.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "plugin_test_support.hpp"

namespace {
namespace fs = std::filesystem;
using vn::host::event_record;
using vn::host::keep_events_through_step;
using vn::host::masked_crc32c;
using vn::host::scalar_event;

TEST(TensorBoard, TheRecordChecksumIsCrc32cMaskedAsTensorFlowMasksIt) {
  // CRC-32C("123456789") is 0xE3069283 (RFC 3720's check value); rotated right by 15 bits
  // and 0xa282ead8 added: 0x2507C60D + 0xA282EAD8 = 0xC78AB0E5.
  EXPECT_EQ(masked_crc32c("123456789"), 0xC78AB0E5u);
}

TEST(TensorBoard, AScalarEventIsTheProtocolBufferOfItsFields) {
  // wall_time 1.0: key 0x09, then 1.0 as a little-endian double; step 300: key 0x10, varint
  // AC 02; summary: key 0x2A, its length, a Value (0x0A, length) of tag "a" (0A 01 61) and
  // simple_value 0.5f (key 0x15, 00 00 00 3F).
  const std::string expected = std::string("\x09\x00\x00\x00\x00\x00\x00\xf0\x3f", 9) + "\x10\xac\x02" +
                               std::string("\x2a\x0a\x0a\x08\x0a\x01" "a" "\x15\x00\x00\x00\x3f", 12);
  EXPECT_EQ(scalar_event(1.0, 300, {{"a", 0.5}}), expected);
}

TEST(TensorBoard, ARecordIsItsLengthAndTheBytesEachWithItsChecksum) {
  const std::string record = event_record("xyz");
  ASSERT_EQ(record.size(), 8u + 4 + 3 + 4);
  EXPECT_EQ(record.substr(0, 8), std::string("\x03\0\0\0\0\0\0\0", 8));
  EXPECT_EQ(record.substr(12, 3), "xyz");
  const std::uint32_t crc = masked_crc32c("xyz");
  EXPECT_EQ(record.substr(15), std::string(reinterpret_cast<const char*>(&crc), 4));
}

TEST(TensorBoard, AResumedRunKeepsTheEventsThroughItsCheckpointAndDropsAHalfWrittenOne) {
  const fs::path file = vn::test::fresh_dir("tensorboard") / "events.out.tfevents.vnhost";
  const std::string first = event_record(scalar_event(1.0, 100, {{"a", 1}}));
  const std::string second = event_record(scalar_event(2.0, 200, {{"a", 2}}));
  const std::string third = event_record(scalar_event(3.0, 300, {{"a", 3}}));
  std::ofstream(file, std::ios::binary) << first << second << third.substr(0, third.size() - 3);
  keep_events_through_step(file, 1000);
  EXPECT_EQ(vn::test::read_file(file), first + second);  // the third was cut short by a kill
  keep_events_through_step(file, 199);
  EXPECT_EQ(vn::test::read_file(file), first);
  // Cut inside a record's header, or in its length's checksum: the whole records stay.
  for (const std::size_t cut : {std::size_t{5}, std::size_t{13}, second.size() - 1}) {
    std::ofstream(file, std::ios::binary) << first << second.substr(0, cut);
    keep_events_through_step(file, 1000);
    EXPECT_EQ(vn::test::read_file(file), first) << "cut at " << cut;
  }
}

}  // namespace
