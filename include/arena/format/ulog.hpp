#pragma once
/// @file PX4 ULog files (the public format of the PX4 documentation, "ULog File Format"), read as a stream.
///
/// A ULog file is a 16-byte header (magic "ULog" 01 12 35, version, start timestamp in µs), a definitions
/// section (flag bits, formats, info, multi-info, parameters, default parameters) and a data section
/// (subscriptions, data, logged strings plain and tagged, sync, dropouts, info and parameter changes). Every
/// message is a 3-byte header (uint16 payload size, uint8 type) and its payload; numbers are little-endian.
///
/// The reader reads the file through a fixed 1 MiB buffer and never holds it whole: data messages are handed
/// one by one to a visitor (DataVisitor) and only their counts and first/last timestamps are kept; everything
/// else (definitions, info, parameters, logged strings, dropouts) is kept in the returned ULog.
///
/// Bad input:
/// - a file whose header or definitions are unusable (wrong magic, an unknown incompatible flag bit, a format
///   that cannot be parsed or resolved, a file cut inside the definitions) throws InvalidInput with one line
///   naming the file and the byte offset;
/// - damage in the data section (a cut message, a data message of an unknown subscription or of a size its
///   format does not allow, a bad sync magic, a message too short for its type) ends the read: everything before
///   the damage is kept and ULog::damage says what was found at which byte offset;
/// - nothing is allocated beyond what the file holds: a message payload is at most 65535 bytes by the format,
///   a format's size is bounded by that (array lengths included), nesting is at most kMaxNesting deep, and the
///   flattened columns of all subscribed formats are at most kMaxColumns.
///
/// Appended data (incompatible flag bit 0 with its offsets): the part before each appended offset may end in a
/// cut message, which is skipped; reading continues at the offset.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace arena::ulog {

/// The file's first 7 bytes.
inline constexpr std::array<unsigned char, 7> kMagic = {0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35};
/// The payload of a sync message.
inline constexpr std::array<unsigned char, 8> kSyncMagic = {0x2f, 0x73, 0x13, 0x20, 0x25, 0x0c, 0xbb, 0x12};
/// How deep formats may nest (PX4's deepest is 3).
inline constexpr int kMaxNesting = 8;
/// How many flattened columns the subscribed formats may have together (a PX4 log has some 10^4).
inline constexpr std::size_t kMaxColumns = std::size_t{1} << 22;

/// True when the file at `path` starts with the ULog magic (false for a file that cannot be read).
bool isULogFile(const std::string& path);

enum class BaseType : std::uint8_t {
  int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64, boolean, character, nested
};
/// The size in bytes of a basic type (0 for nested).
std::size_t typeSize(BaseType type);
bool isInteger(BaseType type);  ///< every type but float32, float64 and nested (bool and char count as integers)

struct Format;

/// One field of a format message, as written ("float[4] q", "esc_report_s[8] esc").
struct FieldDefinition {
  std::string type_name;  ///< "float", "uint8_t", or the name of another format
  BaseType type = BaseType::uint8;
  std::size_t array_size = 0;   ///< 0: a scalar; n: an array of n
  std::string name;
  std::size_t offset = 0;       ///< in the payload of the format (after resolution)
  std::size_t size = 0;         ///< bytes, all elements
  bool isPadding() const { return name.rfind("_padding", 0) == 0; }
};

/// A format message ("name:type name;type name;...") with its fields' offsets resolved.
struct Format {
  std::string name;
  std::vector<FieldDefinition> fields;
  std::size_t size = 0;            ///< bytes (padding included)
  std::uint64_t file_offset = 0;   ///< of its message, for errors
};

/// One scalar of a flattened format: arrays as name[i], nested formats as parent.child; padding left out.
struct Column {
  std::string name;
  BaseType type = BaseType::uint8;
  std::size_t offset = 0;  ///< in the data payload (after the message id)
};

/// One subscription: a topic (format name) and its instance (multi_id), with what was counted of its data.
struct Topic {
  std::string name;
  std::uint8_t multi_id = 0;
  std::uint16_t msg_id = 0;
  /// The flattened columns, in definition order, the timestamp among them (shared by every subscription of the
  /// same format).
  std::shared_ptr<const std::vector<Column>> layout;
  const std::vector<Column>& columns() const { return *layout; }
  std::size_t field_count = 0;     ///< columns other than the timestamp
  std::optional<std::size_t> timestamp_offset;  ///< of a top-level uint64_t timestamp
  std::size_t min_size = 0;        ///< payload bytes without the trailing padding
  std::size_t max_size = 0;        ///< with it
  std::uint64_t message_count = 0;
  std::uint64_t first_timestamp = 0, last_timestamp = 0;  ///< µs, of its data (0 when no data)
  /// The column called `name` (nullptr when there is none).
  const Column* column(const std::string& name) const;
};

/// An info, multi-info, parameter or default-parameter value: its type as written ("char[40]", "int32_t",
/// "float") and its bytes.
struct Value {
  std::string type;
  std::vector<unsigned char> bytes;
  bool isText() const;        ///< a char array
  /// The value as text: a char array up to its first NUL, a number in its shortest exact decimal form, an
  /// array of numbers as "[a, b, ...]", anything else as hexadecimal bytes.
  std::string text() const;
  /// A scalar number (int32_t, float, ...); nullopt for text, arrays and a size that does not fit the type.
  std::optional<double> number() const;
};

struct Info {
  std::string key;
  Value value;
};
/// A multi-info key: its values, each a list of the pieces of one message sequence (is_continued).
struct MultiInfo {
  std::string key;
  std::string type;
  std::vector<std::vector<Value>> values;
};
struct Parameter {
  std::string name;
  Value value;
  std::uint64_t timestamp = 0;  ///< µs, the last data timestamp before a change; 0 for the initial values
};
struct DefaultParameter {
  std::string name;
  Value value;
  std::uint8_t default_types = 0;  ///< bit 0: the system-wide default, bit 1: the default of this configuration
};
/// A logged string ('L', or 'C' with a tag).
struct LoggedString {
  std::uint8_t level = 0;   ///< '0' (emergency) .. '7' (debug), as the byte
  bool tagged = false;
  std::uint16_t tag = 0;
  std::uint64_t timestamp = 0;  ///< µs
  std::string text;
};
/// A dropout: the logger lost `duration_ms` of data after `timestamp` (the last data timestamp before it).
struct Dropout {
  std::uint64_t timestamp = 0;
  std::uint16_t duration_ms = 0;
  std::uint64_t file_offset = 0;
};

struct Header {
  std::uint8_t version = 0;
  std::uint64_t timestamp = 0;  ///< µs, the logger's start
  bool has_flag_bits = false;
  std::array<std::uint8_t, 8> compat_flags{};
  std::array<std::uint8_t, 8> incompat_flags{};
  std::array<std::uint64_t, 3> appended_offsets{};
  bool hasAppendedData() const { return incompat_flags[0] & 1u; }
  bool hasDefaultParameters() const { return compat_flags[0] & 1u; }
};

/// What was found where the read stopped early.
struct Damage {
  std::uint64_t offset = 0;  ///< byte offset of the message (or header) at fault
  std::string reason;
};

/// Everything of a ULog file but its data messages.
struct ULog {
  std::string source;
  std::uint64_t file_size = 0;
  Header header;
  std::map<std::string, Format> formats;
  std::vector<Topic> topics;  ///< in subscription order
  std::vector<Info> infos;
  std::vector<MultiInfo> multi_infos;
  std::vector<Parameter> initial_parameters;
  std::vector<Parameter> changed_parameters;
  std::vector<DefaultParameter> default_parameters;
  std::vector<LoggedString> logged_strings;
  std::vector<Dropout> dropouts;
  std::uint64_t sync_count = 0;
  std::uint64_t last_timestamp = 0;  ///< µs, the largest data timestamp (the header's when no data)
  std::uint64_t data_offset = 0;     ///< where the data section starts
  std::optional<Damage> damage;

  /// The topic `name` of instance `multi_id` (nullptr when not subscribed).
  const Topic* topic(const std::string& name, std::uint8_t multi_id = 0) const;
  /// Every instance of topic `name`, in multi_id order.
  std::vector<const Topic*> instances(const std::string& name) const;
  /// The info value of `key` (nullptr when absent).
  const Value* info(const std::string& key) const;
  /// "<source>: <reason> at byte <offset>; read what came before" (empty without damage).
  std::string damageWarning() const;
};

/// One data message, as handed to the visitor: valid only during the call.
struct DataMessage {
  const Topic* topic = nullptr;
  const unsigned char* payload = nullptr;  ///< after the message id; topic->min_size bytes at least
  std::size_t size = 0;
  std::uint64_t timestamp = 0;  ///< µs (0 when the topic has no timestamp)
  std::uint64_t file_offset = 0;  ///< of the message's header
  /// The column's value as a double (64-bit integers beyond 2^53 rounded).
  double number(const Column& column) const;
  /// The column's value as ulog2csv prints it: integers (bool and char too) as integers, floats in the shortest
  /// decimal form that reads back as the same float (double: the same double).
  std::string text(const Column& column) const;
};

using DataVisitor = std::function<void(const DataMessage&)>;

/// Reads the file at `path`, handing every data message to `visitor` (when set). Throws InvalidInput when the
/// file cannot be read or its header or definitions are unusable (see the file comment).
ULog readULog(const std::string& path, const DataVisitor& visitor = {});
/// The same from bytes in memory (`source` names them in messages).
ULog parseULog(const unsigned char* data, std::size_t size, const std::string& source,
               const DataVisitor& visitor = {});

}  // namespace arena::ulog
