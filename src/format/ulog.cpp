#include "arena/format/ulog.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "arena/core/error.hpp"

namespace arena::ulog {
namespace {

constexpr std::size_t kBufferSize = std::size_t{1} << 20;  // 1 MiB, far above the largest message (65538 bytes)
constexpr std::size_t kMaxPayload = 65535;

std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint64_t u64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::string hex(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", value & 0xffu);
  return text;
}
// A message type for messages: 'D' when printable, else its hexadecimal value.
std::string typeName(unsigned char type) {
  if (type >= 0x20 && type < 0x7f) return std::string("'") + static_cast<char>(type) + "'";
  return hex(type);
}

// The bytes of a file (through a fixed buffer) or of memory, read forward with `need` and `skip`.
class ByteStream {
 public:
  ByteStream(std::FILE* file, std::uint64_t size) : file_(file), owned_(kBufferSize), size_(size) {
    buffer_ = owned_.data();
  }
  ByteStream(const unsigned char* data, std::size_t size) : buffer_(data), size_(size), end_(size), eof_(true) {}

  // Makes `n` bytes available at data(); false when the input ends first (available() says how many are left).
  bool need(std::size_t n) {
    if (end_ - begin_ >= n) return true;
    if (file_ == nullptr || eof_) return false;
    std::memmove(owned_.data(), owned_.data() + begin_, end_ - begin_);
    base_ += begin_;
    end_ -= begin_;
    begin_ = 0;
    while (end_ < owned_.size() && !eof_) {
      const std::size_t got = std::fread(owned_.data() + end_, 1, owned_.size() - end_, file_);
      if (got == 0) eof_ = true;
      end_ += got;
    }
    return end_ - begin_ >= n;
  }
  const unsigned char* data() const { return buffer_ + begin_; }
  std::size_t available() const { return end_ - begin_; }
  void skip(std::size_t n) { begin_ += n; }
  std::uint64_t offset() const { return base_ + begin_; }
  std::uint64_t size() const { return size_; }
  void seek(std::uint64_t offset) {
    if (offset >= base_ && offset <= base_ + end_) {
      begin_ = static_cast<std::size_t>(offset - base_);
      return;
    }
    if (file_ == nullptr) {  // memory: beyond the end
      base_ = offset;
      begin_ = end_ = 0;
      return;
    }
    if (fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0) offset = size_;
    base_ = offset;
    begin_ = end_ = 0;
    eof_ = false;
  }

 private:
  std::FILE* file_ = nullptr;
  std::vector<unsigned char> owned_;
  const unsigned char* buffer_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t base_ = 0;  // file offset of buffer_[0]
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
};

struct BasicType {
  const char* name;
  BaseType type;
};
constexpr BasicType kBasicTypes[] = {
    {"int8_t", BaseType::int8},     {"uint8_t", BaseType::uint8},   {"int16_t", BaseType::int16},
    {"uint16_t", BaseType::uint16}, {"int32_t", BaseType::int32},   {"uint32_t", BaseType::uint32},
    {"int64_t", BaseType::int64},   {"uint64_t", BaseType::uint64}, {"float", BaseType::float32},
    {"double", BaseType::float64},  {"bool", BaseType::boolean},    {"char", BaseType::character}};

std::optional<BaseType> basicType(const std::string& name) {
  for (const auto& t : kBasicTypes)
    if (name == t.name) return t.type;
  return std::nullopt;
}

// A type as written ("float", "char[40]", "px4_s[3]"): its name and array size (0: scalar). False when the
// text is malformed or the array size is outside [1, 65535].
bool splitType(const std::string& text, std::string& name, std::size_t& array_size) {
  const auto open = text.find('[');
  array_size = 0;
  if (open == std::string::npos) {
    name = text;
    return !name.empty();
  }
  if (text.back() != ']' || open == 0) return false;
  const std::string digits = text.substr(open + 1, text.size() - open - 2);
  if (digits.empty() || digits.size() > 5) return false;
  for (char c : digits)
    if (c < '0' || c > '9') return false;
  array_size = static_cast<std::size_t>(std::stoul(digits));
  name = text.substr(0, open);
  return !name.empty() && array_size >= 1 && array_size <= kMaxPayload;
}

// Payload bytes as text: up to the first NUL.
std::string cString(const unsigned char* p, std::size_t n) {
  std::size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

double numberAt(BaseType type, const unsigned char* p) {
  switch (type) {
    case BaseType::int8: return static_cast<std::int8_t>(p[0]);
    case BaseType::uint8: return p[0];
    case BaseType::boolean: return static_cast<std::int8_t>(p[0]);
    case BaseType::character: return static_cast<std::int8_t>(p[0]);
    case BaseType::int16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case BaseType::uint16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case BaseType::int32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case BaseType::uint32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case BaseType::int64: { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
    case BaseType::uint64: { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
    case BaseType::float32: { float v; std::memcpy(&v, p, 4); return v; }
    case BaseType::float64: { double v; std::memcpy(&v, p, 8); return v; }
    case BaseType::nested: break;
  }
  return 0.0;
}

std::string textAt(BaseType type, const unsigned char* p) {
  switch (type) {
    case BaseType::int8:
    case BaseType::boolean:
    case BaseType::character: return std::to_string(static_cast<std::int8_t>(p[0]));
    case BaseType::uint8: return std::to_string(p[0]);
    case BaseType::int16: { std::int16_t v; std::memcpy(&v, p, 2); return std::to_string(v); }
    case BaseType::uint16: { std::uint16_t v; std::memcpy(&v, p, 2); return std::to_string(v); }
    case BaseType::int32: { std::int32_t v; std::memcpy(&v, p, 4); return std::to_string(v); }
    case BaseType::uint32: { std::uint32_t v; std::memcpy(&v, p, 4); return std::to_string(v); }
    case BaseType::int64: { std::int64_t v; std::memcpy(&v, p, 8); return std::to_string(v); }
    case BaseType::uint64: { std::uint64_t v; std::memcpy(&v, p, 8); return std::to_string(v); }
    case BaseType::float32: { float v; std::memcpy(&v, p, 4); return shortestDecimal(v); }
    case BaseType::float64: { double v; std::memcpy(&v, p, 8); return shortestDecimal(v); }
    case BaseType::nested: break;
  }
  return "";
}

// Thrown inside the parser: the offset and reason, turned into an error or a Damage by the caller.
struct Fault {
  std::uint64_t offset;
  std::string reason;
};

class Parser {
 public:
  Parser(ByteStream& in, const std::string& source, const DataVisitor& visitor) : in_(in), visitor_(visitor) {
    log_.source = source;
    log_.file_size = in.size();
  }

  ULog run() {
    try {
      readHeader();
      readDefinitions();
      resolveFormats();
    } catch (const Fault& f) {
      throw InvalidInput(log_.source + ": byte " + std::to_string(f.offset) + ": " + f.reason);
    }
    log_.data_offset = in_.offset();
    log_.last_timestamp = log_.header.timestamp;
    if (log_.header.hasAppendedData())
      for (std::uint64_t o : log_.header.appended_offsets)
        if (o > log_.data_offset && (appended_.empty() || o > appended_.back())) appended_.push_back(o);
    topic_by_id_.assign(65536, -1);
    try {
      readData();
    } catch (const Fault& f) {
      log_.damage = Damage{f.offset, f.reason};
    }
    return std::move(log_);
  }

 private:
  void readHeader() {
    if (!in_.need(16))
      throw Fault{0, "not a ULog file: " + std::to_string(in_.available()) + " bytes, shorter than the 16-byte header"};
    if (!std::equal(kMagic.begin(), kMagic.end(), in_.data()))
      throw Fault{0, "not a ULog file (it does not start with the ULog magic 55 4c 6f 67 01 12 35)"};
    log_.header.version = in_.data()[7];
    log_.header.timestamp = u64(in_.data() + 8);
    in_.skip(16);
  }

  // The definitions section, up to the first message of the data section (not consumed).
  void readDefinitions() {
    while (true) {
      const std::uint64_t at = in_.offset();
      if (!in_.need(3)) {
        if (in_.available() == 0) return;  // a log without data
        throw Fault{at, "the file ends inside a message header in the definitions section"};
      }
      const std::size_t size = u16(in_.data());
      const unsigned char type = in_.data()[2];
      if (type == 'A' || type == 'L' || type == 'C' || type == 'D' || type == 'R' || type == 'S' || type == 'O')
        return;
      if (!in_.need(3 + size))
        throw Fault{at, "the file ends inside a " + typeName(type) + " message of " + std::to_string(size) +
                            " bytes in the definitions section (" + std::to_string(in_.available() - 3) +
                            " left)"};
      const unsigned char* p = in_.data() + 3;
      switch (type) {
        case 'B': readFlagBits(p, size, at); break;
        case 'F': readFormat(p, size, at); break;
        case 'I': log_.infos.push_back(readInfo(p, size, at)); break;
        case 'M': readMultiInfo(p, size, at); break;
        case 'P': {
          Info i = readInfo(p, size, at);
          log_.initial_parameters.push_back({i.key, std::move(i.value), 0});
          break;
        }
        case 'Q': readDefaultParameter(p, size, at); break;
        default:
          if (type == 0 || size == 0)
            throw Fault{at, "message type " + typeName(type) + " of " + std::to_string(size) +
                                " bytes: not a ULog message (corrupt definitions)"};
          break;  // an unknown message type: skipped, as the format asks
      }
      in_.skip(3 + size);
    }
  }

  void readFlagBits(const unsigned char* p, std::size_t size, std::uint64_t at) {
    if (at != 16) throw Fault{at, "flag bits message: it must be the first message, right after the header"};
    if (size < 40) throw Fault{at, "flag bits message of " + std::to_string(size) + " bytes (it has 40)"};
    Header& h = log_.header;
    h.has_flag_bits = true;
    std::copy(p, p + 8, h.compat_flags.begin());
    std::copy(p + 8, p + 16, h.incompat_flags.begin());
    for (int i = 0; i < 3; ++i) h.appended_offsets[i] = u64(p + 16 + 8 * i);
    for (int i = 0; i < 8; ++i) {
      const unsigned unknown = i == 0 ? h.incompat_flags[0] & ~1u : h.incompat_flags[i];
      if (unknown != 0)
        throw Fault{at + 3 + 8 + i, "incompatible flag byte " + std::to_string(i) + " = " +
                                        hex(h.incompat_flags[i]) + ": unknown incompatible bits, the log cannot be read"};
    }
  }

  void readFormat(const unsigned char* p, std::size_t size, std::uint64_t at) {
    const std::string text = cString(p, size);
    const auto colon = text.find(':');
    if (colon == std::string::npos || colon == 0)
      throw Fault{at, "format message \"" + text.substr(0, 60) + "\": expected name:type field;..."};
    Format f;
    f.name = text.substr(0, colon);
    f.file_offset = at;
    std::size_t start = colon + 1;
    while (start < text.size()) {
      auto end = text.find(';', start);
      if (end == std::string::npos) end = text.size();
      const std::string item = text.substr(start, end - start);
      start = end + 1;
      if (item.empty()) continue;
      const auto space = item.find(' ');
      FieldDefinition field;
      if (space == std::string::npos || space + 1 >= item.size() ||
          !splitType(item.substr(0, space), field.type_name, field.array_size))
        throw Fault{at, "format " + f.name + ": field \"" + item.substr(0, 60) +
                            "\": expected \"type name\" or \"type[n] name\" with 1 <= n <= 65535"};
      field.name = item.substr(space + 1);
      const auto basic = basicType(field.type_name);
      field.type = basic ? *basic : BaseType::nested;
      f.fields.push_back(std::move(field));
    }
    if (f.fields.empty()) throw Fault{at, "format " + f.name + ": no fields"};
    log_.formats[f.name] = std::move(f);  // a later definition replaces an earlier one
  }

  Info readInfo(const unsigned char* p, std::size_t size, std::uint64_t at) {
    if (size < 1) throw Fault{at, "info message of 0 bytes"};
    const std::size_t key_len = p[0];
    if (key_len + 1 > size)
      throw Fault{at, "info message: key of " + std::to_string(key_len) + " bytes in a message of " +
                          std::to_string(size)};
    const std::string key(reinterpret_cast<const char*>(p + 1), key_len);
    const auto space = key.find(' ');
    if (space == std::string::npos || space == 0 || space + 1 >= key.size())
      throw Fault{at, "info key \"" + key + "\": expected \"type name\""};
    Info info;
    info.key = key.substr(space + 1);
    info.value.type = key.substr(0, space);
    info.value.bytes.assign(p + 1 + key_len, p + size);
    return info;
  }

  void readMultiInfo(const unsigned char* p, std::size_t size, std::uint64_t at) {
    if (size < 2) throw Fault{at, "multi-info message of " + std::to_string(size) + " bytes"};
    const bool continued = p[0] != 0;
    Info info = readInfo(p + 1, size - 1, at);
    auto it = std::find_if(log_.multi_infos.begin(), log_.multi_infos.end(),
                           [&](const MultiInfo& m) { return m.key == info.key; });
    if (it == log_.multi_infos.end()) {
      log_.multi_infos.push_back({info.key, info.value.type, {}});
      it = log_.multi_infos.end() - 1;
    }
    if (continued && !it->values.empty()) it->values.back().push_back(std::move(info.value));
    else it->values.push_back({std::move(info.value)});
  }

  void readDefaultParameter(const unsigned char* p, std::size_t size, std::uint64_t at) {
    if (size < 2) throw Fault{at, "default parameter message of " + std::to_string(size) + " bytes"};
    Info info = readInfo(p + 1, size - 1, at);
    log_.default_parameters.push_back({info.key, std::move(info.value), p[0]});
  }

  // Offsets and sizes of every format, nested ones first; cycles, undefined types, nesting deeper than
  // kMaxNesting and sizes beyond a message's 65535 bytes are errors naming the format's message.
  void resolveFormats() {
    std::map<std::string, int> height;  // 0: in progress; n: nesting height once resolved
    for (auto& [name, format] : log_.formats) resolve(format, height);
  }
  int resolve(Format& f, std::map<std::string, int>& height) {
    const auto known = height.find(f.name);
    if (known != height.end()) {
      if (known->second == 0) throw Fault{f.file_offset, "format " + f.name + " contains itself"};
      return known->second;
    }
    height[f.name] = 0;
    int h = 1;
    std::size_t offset = 0;
    for (auto& field : f.fields) {
      std::size_t element = typeSize(field.type);
      if (field.type == BaseType::nested) {
        auto it = log_.formats.find(field.type_name);
        if (it == log_.formats.end())
          throw Fault{f.file_offset, "format " + f.name + ": field " + field.name + " has type " + field.type_name +
                                         ", which no format defines"};
        h = std::max(h, 1 + resolve(it->second, height));
        if (h > kMaxNesting)
          throw Fault{f.file_offset, "format " + f.name + ": formats nested more than " + std::to_string(kMaxNesting) +
                                         " deep"};
        element = it->second.size;
      }
      field.offset = offset;
      field.size = element * std::max<std::size_t>(field.array_size, 1);
      offset += field.size;
      if (offset > kMaxPayload - 2)
        throw Fault{f.file_offset, "format " + f.name + ": " + std::to_string(offset) +
                                       " bytes or more, beyond the 65533 a data message can carry"};
    }
    f.size = offset;
    height[f.name] = h;
    return h;
  }

  void flatten(const Format& f, const std::string& prefix, std::size_t base, std::vector<Column>& out) {
    for (const auto& field : f.fields) {
      if (field.isPadding()) continue;
      const std::size_t count = std::max<std::size_t>(field.array_size, 1);
      const std::size_t element = field.size / count;
      for (std::size_t i = 0; i < count; ++i) {
        std::string name = prefix + field.name;
        if (field.array_size > 0) name += "[" + std::to_string(i) + "]";
        const std::size_t offset = base + field.offset + i * element;
        if (field.type == BaseType::nested) {
          flatten(log_.formats.at(field.type_name), name + ".", offset, out);
        } else {
          if (++column_count_ > kMaxColumns)
            throw Fault{f.file_offset, "the subscribed formats have more than " + std::to_string(kMaxColumns) +
                                           " columns together"};
          out.push_back({std::move(name), field.type, offset});
        }
      }
    }
  }

  void readData() {
    std::size_t next_appended = 0;
    while (true) {
      const std::uint64_t at = in_.offset();
      while (next_appended < appended_.size() && appended_[next_appended] <= at) ++next_appended;
      const bool has_next = next_appended < appended_.size();
      if (!in_.need(3)) {
        if (in_.available() == 0) return;
        if (has_next) {
          in_.seek(appended_[next_appended]);
          continue;
        }
        throw Fault{at, "the file ends inside a message header (" + std::to_string(in_.available()) + " bytes left)"};
      }
      const std::size_t size = u16(in_.data());
      const unsigned char type = in_.data()[2];
      if (has_next && at + 3 + size > appended_[next_appended]) {
        // The part before an appended offset may end in a cut message: reading goes on at the offset.
        in_.seek(appended_[next_appended]);
        continue;
      }
      if (!in_.need(3 + size)) {
        if (has_next) {
          in_.seek(appended_[next_appended]);
          continue;
        }
        throw Fault{at, "the file ends inside a " + typeName(type) + " message of " + std::to_string(size) +
                            " bytes (" + std::to_string(in_.available() - 3) + " left)"};
      }
      const unsigned char* p = in_.data() + 3;
      switch (type) {
        case 'D': readDataMessage(p, size, at); break;
        case 'A': subscribe(p, size, at); break;
        case 'R':
          if (size < 2) throw Fault{at, "unsubscription message of " + std::to_string(size) + " bytes (it has 2)"};
          topic_by_id_[u16(p)] = -1;
          break;
        case 'L': {
          if (size < 9) throw Fault{at, "logged string message of " + std::to_string(size) + " bytes (at least 9)"};
          log_.logged_strings.push_back({p[0], false, 0, u64(p + 1), cString(p + 9, size - 9)});
          break;
        }
        case 'C': {
          if (size < 11)
            throw Fault{at, "tagged logged string message of " + std::to_string(size) + " bytes (at least 11)"};
          log_.logged_strings.push_back({p[0], true, u16(p + 1), u64(p + 3), cString(p + 11, size - 11)});
          break;
        }
        case 'S':
          if (size < 8 || !std::equal(kSyncMagic.begin(), kSyncMagic.end(), p))
            throw Fault{at, "sync message without the sync magic"};
          ++log_.sync_count;
          break;
        case 'O':
          if (size < 2) throw Fault{at, "dropout message of " + std::to_string(size) + " bytes (it has 2)"};
          log_.dropouts.push_back({log_.last_timestamp, u16(p), at});
          break;
        case 'I': log_.infos.push_back(readInfo(p, size, at)); break;
        case 'M': readMultiInfo(p, size, at); break;
        case 'P': {
          Info i = readInfo(p, size, at);
          log_.changed_parameters.push_back({i.key, std::move(i.value), log_.last_timestamp});
          break;
        }
        case 'Q': readDefaultParameter(p, size, at); break;
        default:
          if (type == 0 || size == 0)
            throw Fault{at, "message type " + typeName(type) + " of " + std::to_string(size) +
                                " bytes: not a ULog message"};
          break;  // unknown, or only allowed in the definitions ('B', 'F'): skipped
      }
      in_.skip(3 + size);
    }
  }

  void subscribe(const unsigned char* p, std::size_t size, std::uint64_t at) {
    if (size < 4) throw Fault{at, "subscription message of " + std::to_string(size) + " bytes (at least 4)"};
    const std::uint8_t multi_id = p[0];
    const std::uint16_t msg_id = u16(p + 1);
    const std::string name = cString(p + 3, size - 3);
    const auto format = log_.formats.find(name);
    if (format == log_.formats.end())
      throw Fault{at, "subscription of msg_id " + std::to_string(msg_id) + " to \"" + name.substr(0, 60) +
                          "\", which no format defines"};
    if (topic_by_id_[msg_id] >= 0) {
      const Topic& old = log_.topics[static_cast<std::size_t>(topic_by_id_[msg_id])];
      if (old.name == name && old.multi_id == multi_id) return;  // the same subscription again
      throw Fault{at, "msg_id " + std::to_string(msg_id) + " subscribed to " + name + " while it is " + old.name};
    }
    Topic t;
    t.name = name;
    t.multi_id = multi_id;
    t.msg_id = msg_id;
    const Format& f = format->second;
    auto& layout = layouts_[name];
    if (!layout) {
      auto columns = std::make_shared<std::vector<Column>>();
      flatten(f, "", 0, *columns);
      layout = std::move(columns);
    }
    t.layout = layout;
    for (const auto& field : f.fields)
      if (field.name == "timestamp" && field.type == BaseType::uint64 && field.array_size == 0)
        t.timestamp_offset = field.offset;
    t.field_count = t.layout->size() - (t.timestamp_offset ? 1 : 0);
    t.max_size = f.size;
    t.min_size = f.size;
    for (auto it = f.fields.rbegin(); it != f.fields.rend() && it->isPadding(); ++it) t.min_size = it->offset;
    topic_by_id_[msg_id] = static_cast<int>(log_.topics.size());
    log_.topics.push_back(std::move(t));
  }

  void readDataMessage(const unsigned char* p, std::size_t size, std::uint64_t at) {
    if (size < 2) throw Fault{at, "data message of " + std::to_string(size) + " bytes, shorter than its msg_id"};
    const std::uint16_t msg_id = u16(p);
    const int index = topic_by_id_[msg_id];
    if (index < 0) throw Fault{at, "data message of msg_id " + std::to_string(msg_id) + ", which no subscription defines"};
    Topic& t = log_.topics[static_cast<std::size_t>(index)];
    const std::size_t payload = size - 2;
    if (payload < t.min_size || payload > t.max_size)
      throw Fault{at, "data message of " + t.name + " (msg_id " + std::to_string(msg_id) + ") with " +
                          std::to_string(payload) + " bytes, its format has " +
                          (t.min_size == t.max_size ? std::to_string(t.max_size)
                                                    : std::to_string(t.min_size) + " to " + std::to_string(t.max_size))};
    const std::uint64_t timestamp = t.timestamp_offset ? u64(p + 2 + *t.timestamp_offset) : 0;
    if (t.message_count == 0) t.first_timestamp = timestamp;
    t.last_timestamp = timestamp;
    ++t.message_count;
    if (timestamp > log_.last_timestamp) log_.last_timestamp = timestamp;
    if (visitor_) {
      DataMessage m;
      m.topic = &t;
      m.payload = p + 2;
      m.size = payload;
      m.timestamp = timestamp;
      m.file_offset = at;
      visitor_(m);
    }
  }

  ByteStream& in_;
  const DataVisitor& visitor_;
  ULog log_;
  std::vector<std::uint64_t> appended_;
  std::vector<int> topic_by_id_;
  std::map<std::string, std::shared_ptr<const std::vector<Column>>> layouts_;
  std::size_t column_count_ = 0;
};

}  // namespace

std::size_t typeSize(BaseType type) {
  switch (type) {
    case BaseType::int8: case BaseType::uint8: case BaseType::boolean: case BaseType::character: return 1;
    case BaseType::int16: case BaseType::uint16: return 2;
    case BaseType::int32: case BaseType::uint32: case BaseType::float32: return 4;
    case BaseType::int64: case BaseType::uint64: case BaseType::float64: return 8;
    case BaseType::nested: break;
  }
  return 0;
}

bool isInteger(BaseType type) {
  return type != BaseType::float32 && type != BaseType::float64 && type != BaseType::nested;
}

bool isULogFile(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  unsigned char head[7] = {};
  const bool ok = std::fread(head, 1, 7, file) == 7 && std::equal(kMagic.begin(), kMagic.end(), head);
  std::fclose(file);
  return ok;
}

const Column* Topic::column(const std::string& column_name) const {
  for (const auto& c : *layout)
    if (c.name == column_name) return &c;
  return nullptr;
}

bool Value::isText() const { return type.rfind("char[", 0) == 0; }

std::optional<double> Value::number() const {
  const auto basic = basicType(type);
  if (!basic || *basic == BaseType::character || bytes.size() != typeSize(*basic)) return std::nullopt;
  return numberAt(*basic, bytes.data());
}

std::string Value::text() const {
  if (isText()) return cString(bytes.data(), bytes.size());
  std::string name;
  std::size_t count = 0;
  if (splitType(type, name, count)) {
    const auto basic = basicType(name);
    const std::size_t element = basic ? typeSize(*basic) : 0;
    const std::size_t n = std::max<std::size_t>(count, 1);
    if (element > 0 && bytes.size() == element * n) {
      if (count == 0) return textAt(*basic, bytes.data());
      std::string out = "[";
      for (std::size_t i = 0; i < n; ++i) out += (i ? ", " : "") + textAt(*basic, bytes.data() + i * element);
      return out + "]";
    }
  }
  std::string out;
  for (unsigned char b : bytes) {
    char two[3];
    std::snprintf(two, sizeof two, "%02x", b);
    out += two;
  }
  return out;
}

double DataMessage::number(const Column& column) const { return numberAt(column.type, payload + column.offset); }
std::string DataMessage::text(const Column& column) const { return textAt(column.type, payload + column.offset); }

const Topic* ULog::topic(const std::string& topic_name, std::uint8_t multi_id) const {
  for (const auto& t : topics)
    if (t.name == topic_name && t.multi_id == multi_id) return &t;
  return nullptr;
}

std::vector<const Topic*> ULog::instances(const std::string& topic_name) const {
  std::vector<const Topic*> out;
  for (const auto& t : topics)
    if (t.name == topic_name) out.push_back(&t);
  std::sort(out.begin(), out.end(), [](const Topic* a, const Topic* b) { return a->multi_id < b->multi_id; });
  return out;
}

const Value* ULog::info(const std::string& key) const {
  for (auto it = infos.rbegin(); it != infos.rend(); ++it)
    if (it->key == key) return &it->value;
  return nullptr;
}

std::string ULog::damageWarning() const {
  if (!damage) return "";
  return source + ": " + damage->reason + " at byte " + std::to_string(damage->offset) +
         "; the log is read up to there";
}

ULog readULog(const std::string& path, const DataVisitor& visitor) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InvalidInput(path + ": cannot open (" + std::strerror(errno) + ")");
  std::uint64_t size = 0;
  if (fseeko(file.get(), 0, SEEK_END) == 0) size = static_cast<std::uint64_t>(ftello(file.get()));
  std::rewind(file.get());
  ByteStream in(file.get(), size);
  return Parser(in, path, visitor).run();
}

ULog parseULog(const unsigned char* data, std::size_t size, const std::string& source, const DataVisitor& visitor) {
  ByteStream in(data, size);
  return Parser(in, source, visitor).run();
}

}  // namespace arena::ulog
