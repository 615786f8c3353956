// `arena log FLIGHT.ulg`: what a PX4 ULog holds (topics and instances, field and message counts, first/last
// timestamps, duration, dropouts, info messages); with --topic, one topic as CSV with the columns and values of
// PX4's ulog2csv (docs/flight-logs.md).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"
#include "arena/format/ulog.hpp"
#include "command_registry.hpp"

namespace {

using namespace arena;

struct LogOptions {
  std::string file, topic, output;
  int instance = 0;
  std::vector<std::string> fields;
};

std::string seconds(std::uint64_t microseconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", static_cast<double>(microseconds) * 1e-6);
  return text;
}

void printSummary(const ulog::ULog& log) {
  const ulog::Header& h = log.header;
  std::printf("%s: ULog version %u, %.1f MB, start %s s, last data %s s, duration %.1f s\n", log.source.c_str(),
              h.version, static_cast<double>(log.file_size) / 1e6, seconds(h.timestamp).c_str(),
              seconds(log.last_timestamp).c_str(), static_cast<double>(log.last_timestamp - h.timestamp) * 1e-6);
  std::printf("flags: compat 0x%02x (default parameters %s), incompat 0x%02x (appended data %s)",
              h.compat_flags[0], h.hasDefaultParameters() ? "yes" : "no", h.incompat_flags[0],
              h.hasAppendedData() ? "yes" : "no");
  if (h.hasAppendedData()) {
    std::printf(", appended offsets");
    for (std::uint64_t o : h.appended_offsets)
      if (o != 0) std::printf(" %llu", static_cast<unsigned long long>(o));
  }
  std::printf("\n");
  for (const char* key : {"sys_name", "ver_hw", "ver_hw_subtype", "sys_uuid", "ver_sw", "ver_sw_branch",
                          "ver_sw_release", "sys_os_name", "sys_os_ver", "sys_toolchain", "sys_toolchain_ver",
                          "sys_mcu", "time_ref_utc", "replay"})
    if (const ulog::Value* v = log.info(key)) std::printf("info: %s = %s\n", key, v->text().c_str());
  std::size_t others = 0;
  for (const auto& i : log.infos) others += i.key.rfind("sys_", 0) != 0 && i.key.rfind("ver_", 0) != 0;
  std::printf("%zu info messages (%zu more: arena log --info), %zu multi-info keys, %zu parameters (%zu changed, "
              "%zu defaults), %zu logged strings, %llu sync messages\n",
              log.infos.size(), others, log.multi_infos.size(), log.initial_parameters.size(),
              log.changed_parameters.size(), log.default_parameters.size(), log.logged_strings.size(),
              static_cast<unsigned long long>(log.sync_count));
  unsigned long total_ms = 0;
  for (const auto& d : log.dropouts) total_ms += d.duration_ms;
  std::printf("dropouts: %zu, %lu ms in total\n", log.dropouts.size(), total_ms);
  std::printf("\n%-36s %4s %6s %9s %16s %16s %10s\n", "topic", "inst", "fields", "messages", "first (s)",
              "last (s)", "rate (Hz)");
  std::vector<const ulog::Topic*> sorted;
  for (const auto& t : log.topics) sorted.push_back(&t);
  std::stable_sort(sorted.begin(), sorted.end(), [](const ulog::Topic* a, const ulog::Topic* b) {
    return a->name != b->name ? a->name < b->name : a->multi_id < b->multi_id;
  });
  for (const ulog::Topic* t : sorted) {
    // In double: a topic whose timestamps go back has a negative span, not a wrapped one.
    const double span = (static_cast<double>(t->last_timestamp) - static_cast<double>(t->first_timestamp)) * 1e-6;
    const double rate = t->message_count > 1 && span > 0 ? static_cast<double>(t->message_count - 1) / span : 0.0;
    std::printf("%-36s %4u %6zu %9llu %16s %16s %10.2f\n", t->name.c_str(), t->multi_id, t->field_count,
                static_cast<unsigned long long>(t->message_count),
                t->message_count ? seconds(t->first_timestamp).c_str() : "-",
                t->message_count ? seconds(t->last_timestamp).c_str() : "-", rate);
  }
}

void printInfo(const ulog::ULog& log) {
  for (const auto& i : log.infos) std::printf("info %s %s = %s\n", i.value.type.c_str(), i.key.c_str(), i.value.text().c_str());
  for (const auto& m : log.multi_infos)
    for (const auto& pieces : m.values) {
      std::string text;
      for (const auto& piece : pieces) text += piece.text();
      std::printf("multi-info %s %s = %s\n", m.type.c_str(), m.key.c_str(), text.c_str());
    }
  for (const auto& s : log.logged_strings)
    std::printf("log %s [%c]%s %s\n", seconds(s.timestamp).c_str(), s.level,
                s.tagged ? (" tag " + std::to_string(s.tag)).c_str() : "", s.text.c_str());
  for (const auto& d : log.dropouts) std::printf("dropout after %s s: %u ms\n", seconds(d.timestamp).c_str(), d.duration_ms);
}

void writeTopic(const LogOptions& o) {
  // The definitions first (a read without a visitor stops at no data), then the data of the one topic.
  std::FILE* out = stdout;
  std::string temporary;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(nullptr, &std::fclose);
  std::vector<const ulog::Column*> columns;
  std::uint16_t msg_id = 0;
  bool have_topic = false;
  bool header_written = false;
  std::string line;
  const auto visitor = [&](const ulog::DataMessage& m) {
    if (!have_topic) {
      if (m.topic->name != o.topic || m.topic->multi_id != o.instance) return;
      have_topic = true;
      msg_id = m.topic->msg_id;
    }
    if (m.topic->msg_id != msg_id || m.topic->name != o.topic) return;
    if (!header_written) {
      // timestamp first, then the fields in definition order (ulog2csv's columns).
      const ulog::Topic& t = *m.topic;
      const ulog::Column* timestamp = t.column("timestamp");
      if (timestamp) columns.push_back(timestamp);
      if (o.fields.empty()) {
        for (const auto& c : t.columns())
          if (&c != timestamp) columns.push_back(&c);
      } else {
        for (const auto& name : o.fields) {
          const ulog::Column* c = t.column(name);
          if (c == nullptr) {
            std::string known;
            for (const auto& k : t.columns()) known += (known.empty() ? "" : ", ") + k.name;
            throw InvalidInput("--fields: " + name + ": topic " + o.topic + " has no such field (it has " + known + ")");
          }
          if (c != timestamp) columns.push_back(c);
        }
      }
      if (!o.output.empty()) {
        temporary = o.output + ".part";
        file.reset(std::fopen(temporary.c_str(), "wb"));
        if (!file) throw InvalidInput(o.output + ": cannot write");
        out = file.get();
      }
      line.clear();
      for (std::size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + columns[i]->name;
      line += '\n';
      std::fputs(line.c_str(), out);
      header_written = true;
    }
    line.clear();
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i) line += ',';
      line += m.text(*columns[i]);
    }
    line += '\n';
    std::fputs(line.c_str(), out);
  };
  ulog::ULog log;
  try {
    log = ulog::readULog(o.file, visitor);
  } catch (...) {
    if (!temporary.empty()) std::remove(temporary.c_str());
    throw;
  }
  if (log.damage) std::cerr << "arena log: warning: " << log.damageWarning() << '\n';
  if (!header_written) {
    if (!temporary.empty()) std::remove(temporary.c_str());
    std::string known;
    for (const ulog::Topic* t : log.instances(o.topic)) known += (known.empty() ? "" : ", ") + std::to_string(t->multi_id);
    if (!known.empty())
      throw InvalidInput(o.file + ": topic " + o.topic + " instance " + std::to_string(o.instance) +
                         ": no data (instances with a subscription: " + known + ")");
    std::string names;
    for (const auto& t : log.topics)
      if (names.find(" " + t.name + ",") == std::string::npos) names += " " + t.name + ",";
    if (!names.empty()) names.pop_back();
    throw InvalidInput(o.file + ": no topic " + o.topic + " (the log has" + names + ")");
  }
  if (file) {
    file.reset();
    if (std::rename(temporary.c_str(), o.output.c_str()) != 0) {
      std::remove(temporary.c_str());
      throw InvalidInput(o.output + ": cannot write");
    }
    std::cerr << "arena log: wrote " << o.output << '\n';
  }
}

const arena::cli::RegisterCommand log_command("log", [](CLI::App& app) {
  auto o = std::make_shared<LogOptions>();
  auto info = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("log", "What a PX4 ULog flight log holds, or one of its topics as CSV");
  cmd->add_option("file", o->file, "PX4 ULog file (.ulg)")->required();
  cmd->add_option("--topic", o->topic, "Write this topic as CSV: timestamp (us), then its fields (ulog2csv columns)");
  cmd->add_option("--instance", o->instance, "Instance (multi_id) of the topic")->check(cli::countIn(0, 255))
      ->capture_default_str();
  cmd->add_option("--fields", o->fields, "Only these fields, comma-separated (names as in the CSV header)")
      ->delimiter(',');
  cmd->add_option("-o,--output", o->output, "CSV file (default: printed)");
  cmd->add_flag("--info", *info, "Also print every info, multi-info message, logged string and dropout");
  cmd->callback([o, info] {
    if (o->topic.empty()) {
      if (!o->fields.empty() || !o->output.empty())
        throw InvalidInput("--fields and --output need --topic NAME");
      const ulog::ULog log = ulog::readULog(o->file);
      printSummary(log);
      if (*info) printInfo(log);
      if (log.damage) std::cerr << "arena log: warning: " << log.damageWarning() << '\n';
    } else {
      writeTopic(*o);
    }
  });
});

}  // namespace
