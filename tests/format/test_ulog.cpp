// The ULog reader on the real PX4 logs of tests/data/ulog (pyulog's test files) against values obtained
// independently here: messages decoded by hand from their format text and byte offsets, counts and timestamps
// from scripts/ulog_counts.py (a separate Python decoder); on small logs built byte by byte for every message
// type; and on truncated and bit-flipped copies.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arena/core/error.hpp"
#include "arena/format/ulog.hpp"
#include "support/command.hpp"
#include "support/scratch.hpp"
#include "support/ulog_builder.hpp"

namespace {

using namespace arena;
using test::Builder;
using test::Bytes;
using test::cat;
using test::le;

const std::string kData = std::string(ARENA_TEST_DATA_DIR) + "/ulog/";
const std::string kSmall = kData + "sample_log_small.ulg";
const std::string kEvents = kData + "sample_px4_events.ulg";
const std::string kAppended = kData + "sample_appended_multiple.ulg";

Bytes fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

// ------------------------------------------------------------------------------------ the hand decoder
// A message of the file: offset, type and payload.
struct RawMessage {
  std::size_t offset;
  char type;
  Bytes payload;
};
std::vector<RawMessage> rawMessages(const Bytes& b) {
  std::vector<RawMessage> out;
  std::size_t pos = 16;
  while (pos + 3 <= b.size()) {
    const std::size_t size = b[pos] | (b[pos + 1] << 8);
    if (pos + 3 + size > b.size()) break;
    out.push_back({pos, static_cast<char>(b[pos + 2]), Bytes(b.begin() + pos + 3, b.begin() + pos + 3 + size)});
    pos += 3 + size;
  }
  return out;
}
std::size_t sizeOf(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {
      {"int8_t", 1}, {"uint8_t", 1}, {"int16_t", 2}, {"uint16_t", 2}, {"int32_t", 4}, {"uint32_t", 4},
      {"int64_t", 8}, {"uint64_t", 8}, {"float", 4}, {"double", 8}, {"bool", 1}, {"char", 1}};
  return sizes.at(type);
}
// The byte offset of `field` in the top-level format text "name:type a;type[n] b;..." (basic types only before it).
std::size_t offsetIn(const std::string& format_text, const std::string& field) {
  std::size_t offset = 0;
  std::stringstream items(format_text.substr(format_text.find(':') + 1));
  for (std::string item; std::getline(items, item, ';');) {
    if (item.empty()) continue;
    const std::string type = item.substr(0, item.find(' ')), name = item.substr(item.find(' ') + 1);
    if (name == field) return offset;
    const auto open = type.find('[');
    const std::size_t count = open == std::string::npos ? 1 : std::stoul(type.substr(open + 1));
    offset += sizeOf(type.substr(0, open)) * count;
  }
  ADD_FAILURE() << field << " not in " << format_text;
  return 0;
}
template <typename T>
T at(const Bytes& b, std::size_t offset) {
  T v;
  std::memcpy(&v, b.data() + offset, sizeof v);
  return v;
}

// ------------------------------------------------------------------------------------ real logs
TEST(ULogReal, BatteryStatusDecodedByHandFromItsFormatAndOffsets) {
  const Bytes bytes = fileBytes(kSmall);
  const auto raw = rawMessages(bytes);
  std::string format;
  int msg_id = -1;
  for (const auto& m : raw) {
    const std::string text(m.payload.begin(), m.payload.end());
    if (m.type == 'F' && text.rfind("battery_status:", 0) == 0) format = text;
    if (m.type == 'A' && m.payload[0] == 1 && text.substr(3) == "battery_status") msg_id = m.payload[1] | (m.payload[2] << 8);
  }
  ASSERT_FALSE(format.empty());
  ASSERT_GE(msg_id, 0);
  const std::size_t voltage = offsetIn(format, "voltage_v"), current = offsetIn(format, "current_a"),
                    remaining = offsetIn(format, "remaining"), ts = offsetIn(format, "timestamp");
  struct Row { std::uint64_t t; float v, i, r; };
  std::vector<Row> expected;
  for (const auto& m : raw)
    if (m.type == 'D' && (m.payload[0] | (m.payload[1] << 8)) == msg_id)
      expected.push_back({at<std::uint64_t>(m.payload, 2 + ts), at<float>(m.payload, 2 + voltage),
                          at<float>(m.payload, 2 + current), at<float>(m.payload, 2 + remaining)});
  ASSERT_EQ(expected.size(), 21u);

  std::vector<Row> got;
  const ulog::ULog log = ulog::readULog(kSmall, [&](const ulog::DataMessage& m) {
    if (m.topic->name != "battery_status" || m.topic->multi_id != 1) return;
    got.push_back({m.timestamp, static_cast<float>(m.number(*m.topic->column("voltage_v"))),
                   static_cast<float>(m.number(*m.topic->column("current_a"))),
                   static_cast<float>(m.number(*m.topic->column("remaining")))});
  });
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].t, expected[k].t);
    EXPECT_EQ(got[k].v, expected[k].v);
    EXPECT_EQ(got[k].i, expected[k].i);
    EXPECT_EQ(got[k].r, expected[k].r);
  }
  // Plausible physical values: the second battery, a 12-cell pack at ~49.7 V, full.
  EXPECT_NEAR(expected.front().v, 49.74, 0.05);
  EXPECT_NEAR(expected.front().r, 1.0, 0.01);
  EXPECT_FALSE(log.damage);
  const ulog::Topic* t = log.topic("battery_status", 1);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->message_count, 21u);
  EXPECT_EQ(t->first_timestamp, expected.front().t);
  EXPECT_EQ(t->last_timestamp, expected.back().t);
}

TEST(ULogReal, InfoAndHeaderAsWrittenInTheFile) {
  const ulog::ULog log = ulog::readULog(kSmall);
  EXPECT_EQ(log.header.version, 1);
  EXPECT_EQ(log.header.timestamp, 20309082u);  // bytes 8..15: 5a e4 35 01 00 00 00 00
  ASSERT_NE(log.info("ver_hw"), nullptr);
  EXPECT_EQ(log.info("ver_hw")->text(), "CUBEPILOT_CUBEORANGE");
  EXPECT_EQ(log.info("ver_sw_branch")->text(), "v1.11.2_w_rc_sysid");
  EXPECT_EQ(log.info("sys_name")->text(), "PX4");
  EXPECT_EQ(*log.info("ver_sw_release")->number(), 0x010b0200 + 0);  // v1.11.2 development (bytes 00 02 0b 01)
  EXPECT_EQ(log.initial_parameters.size(), 980u);
}

TEST(ULogReal, NestedTypesFlattenedWithDotsAndArraysWithIndices) {
  const ulog::ULog log = ulog::readULog(kEvents);
  // esc_status holds esc_report esc[8]: its columns are esc[i].field.
  const ulog::Topic* esc = log.topic("esc_status");
  ASSERT_NE(esc, nullptr);
  EXPECT_NE(esc->column("esc[0].esc_rpm"), nullptr);
  EXPECT_NE(esc->column("esc[7].esc_rpm"), nullptr);
  EXPECT_EQ(esc->column("esc[8].esc_rpm"), nullptr);
  for (const auto& c : esc->columns()) EXPECT_EQ(c.name.find("_padding"), std::string::npos) << c.name;
  // The nested element's offset: esc[1].x - esc[0].x is the size of esc_report_s.
  const auto& f = log.formats.at("esc_report");
  EXPECT_EQ(esc->column("esc[1].esc_rpm")->offset - esc->column("esc[0].esc_rpm")->offset, f.size);
  EXPECT_TRUE(log.header.hasDefaultParameters());
  EXPECT_EQ(log.default_parameters.size(), 62u);
  EXPECT_GT(log.sync_count, 0u);
}

// The counts and timestamps of scripts/ulog_counts.py, an independent decoder in Python.
nlohmann::json pythonCounts(const std::string& path, const std::string& extra = "") {
  const std::string cmd = "python3 " + std::string(ARENA_SOURCE_DIR) + "/scripts/ulog_counts.py " + path + " " + extra;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
  if (pipe) pclose(pipe);
  return nlohmann::json::parse(out);
}
bool havePython() { return std::system("python3 -c 'import json, struct' > /dev/null 2>&1") == 0; }

class ULogAgainstPython : public ::testing::TestWithParam<std::string> {};
TEST_P(ULogAgainstPython, CountsAndTimestampsPerTopicAndInstance) {
  if (!havePython()) GTEST_SKIP() << "python3 not found";
  const std::string path = kData + GetParam();
  const nlohmann::json expected = pythonCounts(path);
  const ulog::ULog log = ulog::readULog(path);
  EXPECT_FALSE(log.damage) << log.damageWarning();
  EXPECT_EQ(log.header.timestamp, expected["start"].get<std::uint64_t>());
  EXPECT_EQ(log.last_timestamp, expected["last"].get<std::uint64_t>());
  EXPECT_EQ(log.dropouts.size(), expected["dropouts"].get<std::size_t>());
  EXPECT_EQ(log.sync_count, expected["syncs"].get<std::uint64_t>());
  EXPECT_EQ(log.logged_strings.size(), expected["strings"].get<std::size_t>());
  ASSERT_EQ(log.topics.size(), expected["topics"].size());
  for (const auto& e : expected["topics"]) {
    const ulog::Topic* t = log.topic(e["name"].get<std::string>(), e["multi_id"].get<std::uint8_t>());
    ASSERT_NE(t, nullptr) << e.dump();
    EXPECT_EQ(t->message_count, e["count"].get<std::uint64_t>()) << t->name;
    EXPECT_EQ(t->first_timestamp, e["first"].get<std::uint64_t>()) << t->name;
    EXPECT_EQ(t->last_timestamp, e["last"].get<std::uint64_t>()) << t->name;
  }
}
INSTANTIATE_TEST_SUITE_P(Logs, ULogAgainstPython,
                         ::testing::Values("sample_log_small.ulg", "sample_px4_events.ulg",
                                           "sample_appended_multiple.ulg"));

TEST(ULogReal, AppendedDataIsReadAtEveryOffset) {
  const ulog::ULog log = ulog::readULog(kAppended);
  EXPECT_TRUE(log.header.hasAppendedData());
  // The flag bits as written: offsets 0x6a0c1, 0x6e4f1, 0x72921 (bytes 27..50 of the file).
  EXPECT_EQ(log.header.appended_offsets[0], 0x6a0c1u);
  EXPECT_EQ(log.header.appended_offsets[1], 0x6e4f1u);
  EXPECT_EQ(log.header.appended_offsets[2], 0x72921u);
  EXPECT_FALSE(log.damage) << log.damageWarning();
  // Each appended part is one multi-info message, a hardfault dump (key "char[17424] hardfault_plain", not
  // continued), each read at its offset.
  const ulog::MultiInfo* dump = nullptr;
  for (const auto& m : log.multi_infos)
    if (m.key == "hardfault_plain") dump = &m;
  ASSERT_NE(dump, nullptr);
  EXPECT_EQ(dump->type, "char[17424]");
  ASSERT_EQ(dump->values.size(), 3u);
  for (const auto& pieces : dump->values) {
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0].bytes.size(), 0x6e4f1u - 0x6a0c1u - 3 - 2 - 27);
  }
}

// ------------------------------------------------------------------------------------ damaged copies
struct Seen {
  std::uint64_t offset, timestamp;
  std::uint16_t msg_id;
  bool operator==(const Seen& o) const { return offset == o.offset && timestamp == o.timestamp && msg_id == o.msg_id; }
};
std::vector<Seen> seen(const Bytes& b, ulog::ULog* out = nullptr) {
  std::vector<Seen> s;
  ulog::ULog log = ulog::parseULog(b.data(), b.size(), "copy.ulg", [&](const ulog::DataMessage& m) {
    s.push_back({m.file_offset, m.timestamp, m.topic->msg_id});
  });
  if (out) *out = std::move(log);
  return s;
}

TEST(ULogDamage, TruncatedCopiesKeepEverythingBeforeTheCutAndNameItsOffset) {
  const Bytes full = fileBytes(kSmall);
  ulog::ULog whole;
  const std::vector<Seen> all = seen(full, &whole);
  ASSERT_FALSE(whole.damage);
  const auto raw = rawMessages(full);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    // A cut inside a random message of the data section.
    std::size_t i = 0;
    while (raw[i].offset < whole.data_offset) i = std::uniform_int_distribution<std::size_t>(0, raw.size() - 1)(rng);
    const RawMessage& m = raw[i];
    const std::size_t cut = m.offset + 1 + rng() % (m.payload.size() + 2);
    Bytes part(full.begin(), full.begin() + cut);
    ulog::ULog log;
    const std::vector<Seen> got = seen(part, &log);
    ASSERT_TRUE(log.damage) << "cut at " << cut;
    EXPECT_EQ(log.damage->offset, m.offset);
    EXPECT_NE(log.damageWarning().find("at byte " + std::to_string(m.offset)), std::string::npos);
    std::size_t before = 0;
    while (before < all.size() && all[before].offset < m.offset) ++before;
    ASSERT_EQ(got.size(), before);
    EXPECT_TRUE(std::equal(got.begin(), got.end(), all.begin()));
  }
  // A cut between two messages is a clean end: no damage.
  Bytes clean(full.begin(), full.begin() + raw[raw.size() / 2].offset);
  ulog::ULog log;
  seen(clean, &log);
  EXPECT_FALSE(log.damage);
}

TEST(ULogDamage, HeaderOrDefinitionsUnusableIsAOneLineError) {
  const Bytes full = fileBytes(kSmall);
  const ulog::ULog log = ulog::readULog(kSmall);
  const auto expectError = [](const Bytes& b, const std::string& part) {
    try {
      ulog::parseULog(b.data(), b.size(), "bad.ulg");
      ADD_FAILURE() << "no error for " << part;
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(part), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
      EXPECT_EQ(what.rfind("bad.ulg: ", 0), 0u) << what;
    }
  };
  expectError(Bytes(full.begin(), full.begin() + 10), "shorter than the 16-byte header");
  Bytes magic = full;
  magic[3] = 'X';
  expectError(magic, "ULog magic");
  // Cut inside a message of the definitions (among the parameters).
  std::size_t inside = 0;
  for (const auto& m : rawMessages(full))
    if (m.offset > log.data_offset / 2) {
      inside = m.offset + 5;
      break;
    }
  expectError(Bytes(full.begin(), full.begin() + static_cast<long>(inside)), "definitions section");
  // An unknown incompatible flag bit (byte 0, bit 1): offset of that byte is 16 + 3 + 8.
  Bytes flags = full;
  flags[16 + 3 + 8] |= 0x02;
  expectError(flags, "byte 27: incompatible flag byte 0 = 0x02");
}

TEST(ULogDamage, BitFlippedCopiesNeverCrashAndKeepWhatCameBefore) {
  const Bytes full = fileBytes(kSmall);
  ulog::ULog whole;
  const std::vector<Seen> all = seen(full, &whole);
  std::map<std::uint64_t, std::size_t> end_of;  // offset -> end of each message of the original
  for (const auto& m : rawMessages(full)) end_of[m.offset] = m.offset + 3 + m.payload.size();
  std::mt19937 rng(11);
  int damaged = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Bytes copy = full;
    const std::size_t flip = whole.data_offset + rng() % (full.size() - whole.data_offset);
    copy[flip] ^= static_cast<unsigned char>(1u << (rng() % 8));
    ulog::ULog log;
    const std::vector<Seen> got = seen(copy, &log);
    damaged += log.damage ? 1 : 0;
    // Every data message whose bytes end before the flip is read as in the original.
    std::size_t intact = 0;
    while (intact < all.size() && end_of.at(all[intact].offset) <= flip) ++intact;
    ASSERT_GE(got.size(), intact) << "flip at " << flip;
    EXPECT_TRUE(std::equal(all.begin(), all.begin() + static_cast<long>(intact), got.begin())) << "flip at " << flip;
    // Damage, if any, is found at or after the message that holds the flipped bit.
    const std::uint64_t holder = std::prev(end_of.upper_bound(flip))->first;
    if (log.damage) {
      EXPECT_GE(log.damage->offset, holder) << "flip at " << flip;
    }
  }
  EXPECT_GT(damaged, 0);  // some flips hit a size, an id or a type
}

// ------------------------------------------------------------------------------------ built logs
ulog::ULog parse(const Bytes& b, const ulog::DataVisitor& v = {}) { return ulog::parseULog(b.data(), b.size(), "t.ulg", v); }

// Every message type of the format, nested types, arrays, padding and two instances.
Builder everyMessage() {
  Builder b;
  b.flags(1, 0)
      .format("vec_s:float x;float y;uint8_t[3] _padding0;")
      .format("demo:uint64_t timestamp;int16_t a;vec_s[2] v;char[3] c;bool ok;uint8_t[2] _padding1;")
      .info("char[5] sys_name", Bytes{'A', 'R', 'E', 'N', 'A'})
      .info("int32_t ver_sw_release", le<std::int32_t>(0x01020304))
      .info("char[4] perf", Bytes{'a', 'b', 'c', 'd'}, 'M', 0)
      .info("char[4] perf", Bytes{'e', 'f', 'g', 'h'}, 'M', 1)
      .info("int32_t SYS_AUTOSTART", le<std::int32_t>(4001), 'P')
      .info("float MPC_XY_VEL", le<float>(2.5f), 'Q', 3)
      .message('X', Bytes{1, 2, 3})  // an unknown message type: skipped
      .subscribe(0, 7, "demo")
      .subscribe(1, 9, "demo");
  const auto demo = [](std::uint64_t t, std::int16_t a, float x0, bool padded) {
    Bytes p = cat({le(t), le(a), le(x0), le(2.0f), Bytes{0, 0, 0}, le(-1.5f), le(4.0f), Bytes{0, 0, 0},
                   Bytes{'h', 'i', 0}, Bytes{1}});
    if (padded) p.insert(p.end(), {0, 0});
    return p;
  };
  b.data(7, demo(2000, -3, 0.1f, true))
      .data(9, demo(2100, 5, 7.0f, false))  // without its trailing padding: allowed
      .message('L', cat({Bytes{'6'}, le<std::uint64_t>(2150), Bytes{'h', 'e', 'l', 'l', 'o'}}))
      .message('C', cat({Bytes{'4'}, le<std::uint16_t>(12), le<std::uint64_t>(2160), Bytes{'t', 'a', 'g', 0}}))
      .message('S', Bytes(ulog::kSyncMagic.begin(), ulog::kSyncMagic.end()))
      .message('O', le<std::uint16_t>(40))
      .info("float MPC_XY_VEL", le<float>(3.0f), 'P')
      .data(7, demo(3000, 8, 0.2f, true))
      .message('R', le<std::uint16_t>(9));
  return b;
}

TEST(ULogBuilt, EveryMessageType) {
  std::vector<std::string> rows;
  const ulog::ULog log = parse(everyMessage().bytes(), [&](const ulog::DataMessage& m) {
    std::string row = std::to_string(m.topic->multi_id);
    for (const auto& c : m.topic->columns()) row += " " + c.name + "=" + m.text(c);
    rows.push_back(row);
  });
  EXPECT_FALSE(log.damage) << log.damageWarning();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "0 timestamp=2000 a=-3 v[0].x=0.1 v[0].y=2 v[1].x=-1.5 v[1].y=4 c[0]=104 c[1]=105 c[2]=0 ok=1");
  EXPECT_EQ(rows[1].substr(0, 22), "1 timestamp=2100 a=5 v");
  const ulog::Topic* t = log.topic("demo", 0);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->field_count, 9u);
  EXPECT_EQ(t->max_size, 8u + 2 + 2 * 11 + 3 + 1 + 2);
  EXPECT_EQ(t->min_size, t->max_size - 2);
  EXPECT_EQ(t->message_count, 2u);
  EXPECT_EQ(t->first_timestamp, 2000u);
  EXPECT_EQ(t->last_timestamp, 3000u);
  EXPECT_EQ(log.instances("demo").size(), 2u);
  EXPECT_EQ(log.info("sys_name")->text(), "ARENA");
  EXPECT_EQ(*log.info("ver_sw_release")->number(), 0x01020304);
  ASSERT_EQ(log.multi_infos.size(), 1u);
  ASSERT_EQ(log.multi_infos[0].values.size(), 1u);
  EXPECT_EQ(log.multi_infos[0].values[0].size(), 2u);
  EXPECT_EQ(log.initial_parameters.at(0).name, "SYS_AUTOSTART");
  EXPECT_EQ(*log.initial_parameters.at(0).value.number(), 4001);
  ASSERT_EQ(log.default_parameters.size(), 1u);
  EXPECT_EQ(log.default_parameters[0].default_types, 3);
  EXPECT_EQ(*log.default_parameters[0].value.number(), 2.5);
  ASSERT_EQ(log.changed_parameters.size(), 1u);
  EXPECT_EQ(log.changed_parameters[0].timestamp, 2100u);
  ASSERT_EQ(log.logged_strings.size(), 2u);
  EXPECT_EQ(log.logged_strings[0].text, "hello");
  EXPECT_FALSE(log.logged_strings[0].tagged);
  EXPECT_TRUE(log.logged_strings[1].tagged);
  EXPECT_EQ(log.logged_strings[1].tag, 12);
  EXPECT_EQ(log.logged_strings[1].text, "tag");
  EXPECT_EQ(log.logged_strings[1].timestamp, 2160u);
  EXPECT_EQ(log.sync_count, 1u);
  ASSERT_EQ(log.dropouts.size(), 1u);
  EXPECT_EQ(log.dropouts[0].duration_ms, 40);
  EXPECT_EQ(log.dropouts[0].timestamp, 2100u);
  EXPECT_EQ(log.last_timestamp, 3000u);
  EXPECT_TRUE(log.header.hasDefaultParameters());
}

TEST(ULogBuilt, DamageInTheDataSectionStopsTheReadAtItsOffset) {
  // A data message of a size its format does not allow.
  Builder b = everyMessage();
  const std::size_t at = b.size();
  b.data(7, Bytes(5, 0)).data(7, Bytes(38, 0));
  ulog::ULog log = parse(b.bytes());
  ASSERT_TRUE(log.damage);
  EXPECT_EQ(log.damage->offset, at);
  EXPECT_NE(log.damage->reason.find("with 5 bytes, its format has 36 to 38"), std::string::npos) << log.damage->reason;
  EXPECT_EQ(log.topic("demo")->message_count, 2u);
  // Data of an unsubscribed id (9 was removed), a bad sync, a zero type.
  for (const Bytes& bad : {cat({le<std::uint16_t>(9), Bytes(36, 0)}), Bytes{}}) {
    Builder c = everyMessage();
    const std::size_t offset = c.size();
    if (bad.empty()) c.message('S', Bytes(8, 0));
    else c.message('D', bad);
    log = parse(c.bytes());
    ASSERT_TRUE(log.damage);
    EXPECT_EQ(log.damage->offset, offset);
  }
  Builder z = everyMessage();
  const std::size_t zero = z.size();
  z.message(0, Bytes(4, 0));
  log = parse(z.bytes());
  ASSERT_TRUE(log.damage);
  EXPECT_EQ(log.damage->offset, zero);
}

TEST(ULogBuilt, AppendedOffsetsSkipTheCutMessageBeforeThem) {
  Builder b;
  b.flags(0, 1, {0, 0, 0}).format("t:uint64_t timestamp;float x;").subscribe(0, 1, "t");
  b.data(1, cat({le<std::uint64_t>(10), le(1.0f)}));
  // A message cut short by the appended data: its size says 14 bytes, only 5 are there.
  b.message('D', Bytes{1, 0, 20, 0, 0});
  b.bytes().resize(b.size() - 3);
  const std::size_t offset = b.size();
  b.data(1, cat({le<std::uint64_t>(30), le(3.0f)}));
  std::memcpy(b.bytes().data() + 16 + 3 + 16, &offset, 8);
  std::vector<double> xs;
  const ulog::ULog log = parse(b.bytes(), [&](const ulog::DataMessage& m) { xs.push_back(m.number(m.topic->columns()[1])); });
  EXPECT_FALSE(log.damage) << log.damageWarning();
  EXPECT_EQ(xs, (std::vector<double>{1.0, 3.0}));
  // Without the flag bit, the same bytes are damage at the cut message.
  Bytes plain = b.bytes();
  plain[16 + 3 + 8] = 0;
  const ulog::ULog cut = parse(plain);
  ASSERT_TRUE(cut.damage);
}

TEST(ULogBuilt, AbsurdFormatsAreRejectedWithTheirOffset) {
  const auto expectError = [](const std::string& format_text, const std::string& part) {
    Builder b;
    b.format("ok:uint64_t timestamp;");
    const std::size_t at = b.size();
    b.format(format_text).subscribe(0, 1, "ok");
    try {
      parse(b.bytes());
      ADD_FAILURE() << format_text;
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("byte " + std::to_string(at) + ": "), std::string::npos) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
    }
  };
  expectError("big:uint8_t[70000] x;", "1 <= n <= 65535");
  expectError("zero:uint8_t[0] x;", "1 <= n <= 65535");
  expectError("wide:double[9000] x;", "beyond the 65533");
  expectError("self:self[2] x;", "contains itself");
  expectError("missing:nothing_s x;", "which no format defines");
  expectError("noname:float;", "expected \"type name\"");
  expectError("nocolon", "expected name:type");
  // Nested deeper than kMaxNesting.
  Builder deep;
  deep.format("n0:uint8_t x;");
  for (int i = 1; i <= ulog::kMaxNesting + 2; ++i)
    deep.format("n" + std::to_string(i) + ":n" + std::to_string(i - 1) + " x;");
  EXPECT_THROW(parse(deep.bytes()), InvalidInput);
  // Subscribing the same big format on many ids shares its columns.
  Builder many;
  many.format("wide:uint64_t timestamp;uint8_t[60000] x;");
  for (int id = 0; id < 2000; ++id) many.subscribe(0, static_cast<std::uint16_t>(id), "wide");
  const ulog::ULog log = parse(many.bytes());
  ASSERT_EQ(log.topics.size(), 2000u);
  EXPECT_EQ(log.topics.front().layout.get(), log.topics.back().layout.get());
}

// ------------------------------------------------------------------------------------ arena log
TEST(ULogCli, TopicCsvHasUlog2csvColumnsAndExactValues) {
  const std::string out = test::scratchPath("battery.csv");
  const auto run = test::runArena("log " + kSmall + " --topic battery_status --instance 1 -o " + out);
  ASSERT_EQ(run.code, 0) << run.out;
  std::ifstream in(out);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.rfind("timestamp,voltage_v,voltage_filtered_v,current_a,", 0), 0u) << header;
  EXPECT_NE(header.find(",voltage_cell_v[0],voltage_cell_v[1],"), std::string::npos);
  // The first row decoded by hand (BatteryStatusDecodedByHand... has the offsets): the values read back exactly.
  const Bytes bytes = fileBytes(kSmall);
  std::stringstream cells(first);
  std::string timestamp, voltage;
  std::getline(cells, timestamp, ',');
  std::getline(cells, voltage, ',');
  const ulog::ULog log = ulog::readULog(kSmall);
  EXPECT_EQ(std::stoull(timestamp), log.topic("battery_status", 1)->first_timestamp);
  EXPECT_EQ(std::strtof(voltage.c_str(), nullptr), 49.744926f);  // BatteryStatusDecodedByHand...: 49.744926452636719
  std::size_t rows = 1;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 21u);

  const auto fields = test::runArena("log " + kSmall + " --topic battery_status --fields current_a,voltage_v");
  ASSERT_EQ(fields.code, 0) << fields.out;
  EXPECT_EQ(fields.out.substr(0, fields.out.find('\n')), "timestamp,current_a,voltage_v");
  const auto missing = test::runArena("log " + kSmall + " --topic no_such_topic");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("no topic no_such_topic"), std::string::npos) << missing.out;
  const auto field = test::runArena("log " + kSmall + " --topic battery_status --fields volts");
  EXPECT_EQ(field.code, 2);
  EXPECT_NE(field.out.find("--fields: volts"), std::string::npos) << field.out;
}

TEST(ULogCli, SummaryListsTopicsInstancesAndInfo) {
  const auto run = test::runArena("log " + kSmall);
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("info: ver_hw = CUBEPILOT_CUBEORANGE"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("dropouts: 1, 30 ms in total"), std::string::npos);
  // battery_status instance 1: 34 fields, 21 messages, 20.630671 .. 26.630309 s.
  EXPECT_NE(run.out.find("battery_status                          1     34        21        20.630671        26.630309"),
            std::string::npos)
      << run.out;
  const std::string cut = test::scratchPath("cut.ulg");
  const Bytes bytes = fileBytes(kSmall);
  std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), 600000);
  const auto damaged = test::runArena("log " + cut);
  EXPECT_EQ(damaged.code, 0);
  EXPECT_NE(damaged.out.find("warning: " + cut + ": the file ends inside"), std::string::npos) << damaged.out;
  const auto notulog = test::runArena("log " + std::string(ARENA_TEST_DATA_DIR) + "/README.md");
  EXPECT_EQ(notulog.code, 2);
  EXPECT_NE(notulog.out.find("not a ULog file"), std::string::npos);
}

}  // namespace
