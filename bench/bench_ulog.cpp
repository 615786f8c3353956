// The ULog reader's speed on a generated log: writes a ULog of --size-mb megabytes (default 1024) in /tmp with
// PX4-like topics (sensor_combined at 200 Hz, vehicle_local_position at 100 Hz, vehicle_attitude at 200 Hz,
// battery_status at 10 Hz in two instances, a sync message every second, a logged string every 10 s), reads it
// --runs times (default 3) decoding one column of every data message, prints each time, the median, the
// throughput and the peak resident memory, then deletes the file.
//   bench_ulog [--size-mb N] [--runs N] [--path FILE]
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "arena/format/ulog.hpp"

namespace {

struct Writer {
  std::FILE* file;
  std::vector<unsigned char> buffer;
  void message(char type, const unsigned char* payload, std::size_t size) {
    const unsigned char header[3] = {static_cast<unsigned char>(size & 0xff), static_cast<unsigned char>(size >> 8),
                                     static_cast<unsigned char>(type)};
    std::fwrite(header, 1, 3, file);
    std::fwrite(payload, 1, size, file);
  }
  void text(char type, const std::string& s) { message(type, reinterpret_cast<const unsigned char*>(s.data()), s.size()); }
};

struct GeneratedTopic {
  std::string name;
  std::uint8_t multi_id;
  std::uint16_t msg_id;
  std::size_t size;         // payload after the msg_id
  std::uint64_t period_us;
};

std::uint64_t generate(const std::string& path, std::uint64_t target_bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    std::exit(1);
  }
  std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
  Writer w{f, {}};
  const unsigned char head[16] = {0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35, 0x01, 0x40, 0x42, 0x0f, 0, 0, 0, 0, 0};
  std::fwrite(head, 1, 16, f);
  const std::vector<std::pair<std::string, std::string>> formats = {
      {"sensor_combined", "uint64_t timestamp;float[3] gyro_rad;uint32_t gyro_integral_dt;int32_t accelerometer_timestamp_relative;float[3] accelerometer_m_s2;uint32_t accelerometer_integral_dt;uint8_t accelerometer_clipping;uint8_t[3] _padding0;"},
      {"vehicle_local_position", "uint64_t timestamp;bool xy_valid;bool z_valid;bool v_xy_valid;bool v_z_valid;float x;float y;float z;float vx;float vy;float vz;float z_deriv;float ax;float ay;float az;float heading;float delta_heading;float dist_bottom;float eph;float epv;float evh;float evv;uint64_t ref_timestamp;double ref_lat;double ref_lon;float ref_alt;uint8_t[4] _padding0;"},
      {"vehicle_attitude", "uint64_t timestamp;float[4] q;float[4] delta_q_reset;uint8_t quat_reset_counter;uint8_t[7] _padding0;"},
      {"battery_status", "uint64_t timestamp;float voltage_v;float voltage_filtered_v;float current_a;float current_filtered_a;float average_current_a;float discharged_mah;float remaining;float scale;float temperature;int32_t cell_count;float[10] voltage_cell_v;uint16_t capacity;uint8_t connected;uint8_t[5] _padding0;"}};
  for (const auto& [name, fields] : formats) w.text('F', name + ":" + fields);
  w.text('I', std::string("\x10") + "char[3] sys_namePX4");
  std::vector<GeneratedTopic> topics = {{"sensor_combined", 0, 0, 48, 5000},
                                        {"vehicle_local_position", 0, 1, 108, 10000},
                                        {"vehicle_attitude", 0, 2, 48, 5000},
                                        {"battery_status", 0, 3, 96, 100000},
                                        {"battery_status", 1, 4, 96, 100000}};
  for (const auto& t : topics) {
    std::string p = {static_cast<char>(t.multi_id), static_cast<char>(t.msg_id & 0xff), static_cast<char>(t.msg_id >> 8)};
    w.text('A', p + t.name);
  }
  const unsigned char sync[8] = {0x2f, 0x73, 0x13, 0x20, 0x25, 0x0c, 0xbb, 0x12};
  std::uint64_t written = 16, t_us = 1000000, state = 12345;
  std::vector<unsigned char> payload(2 + 200);
  std::vector<std::uint64_t> next(topics.size(), t_us);
  while (written < target_bytes) {
    for (std::size_t k = 0; k < topics.size(); ++k) {
      const GeneratedTopic& t = topics[k];
      if (next[k] > t_us) continue;
      next[k] += t.period_us;
      payload[0] = static_cast<unsigned char>(t.msg_id & 0xff);
      payload[1] = static_cast<unsigned char>(t.msg_id >> 8);
      std::memcpy(payload.data() + 2, &t_us, 8);
      for (std::size_t i = 10; i < 2 + t.size; i += 4) {  // floats from a small LCG
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const float v = static_cast<float>(state >> 40) * 1e-6f;
        std::memcpy(payload.data() + i, &v, std::min<std::size_t>(4, 2 + t.size - i));
      }
      w.message('D', payload.data(), 2 + t.size);
      written += 3 + 2 + t.size;
    }
    if (t_us % 1000000 == 0) {
      w.message('S', sync, 8);
      written += 11;
    }
    if (t_us % 10000000 == 0) {
      unsigned char log[9 + 12] = {'6'};
      std::memcpy(log + 1, &t_us, 8);
      std::memcpy(log + 9, "still flying", 12);
      w.message('L', log, sizeof log);
      written += 3 + sizeof log;
    }
    t_us += 5000;
  }
  std::fclose(f);
  return written;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t size_mb = 1024;
  int runs = 3;
  std::string path = "/tmp/bench_ulog_" + std::to_string(::getpid()) + ".ulg";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--size-mb") size_mb = std::stoull(argv[i + 1]);
    else if (a == "--runs") runs = std::stoi(argv[i + 1]);
    else if (a == "--path") path = argv[i + 1];
  }
  const std::uint64_t bytes = generate(path, size_mb << 20);
  std::printf("generated %s: %.1f MB\n", path.c_str(), static_cast<double>(bytes) / 1e6);
  std::vector<double> seconds;
  std::uint64_t messages = 0;
  double checksum = 0.0;
  for (int r = 0; r < runs; ++r) {
    messages = 0;
    checksum = 0.0;
    const auto start = std::chrono::steady_clock::now();
    const arena::ulog::ULog log = arena::ulog::readULog(path, [&](const arena::ulog::DataMessage& m) {
      ++messages;
      checksum += m.number(m.topic->columns()[1]);
    });
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::printf("run %d: %.3f s, %llu data messages, %zu topics, %llu syncs%s\n", r + 1, seconds.back(),
                static_cast<unsigned long long>(messages), log.topics.size(),
                static_cast<unsigned long long>(log.sync_count), log.damage ? " (damage!)" : "");
  }
  std::remove(path.c_str());
  std::sort(seconds.begin(), seconds.end());
  const double median = seconds[seconds.size() / 2];
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("median of %d: %.3f s for %.1f MB (%.0f MB/s), peak resident memory %.1f MB (checksum %g)\n", runs,
              median, static_cast<double>(bytes) / 1e6, static_cast<double>(bytes) / 1e6 / median,
              static_cast<double>(usage.ru_maxrss) / 1024.0, checksum);
  return 0;
}
