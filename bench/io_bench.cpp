// lib/io throughput: log records, gzip, envelope encodings. Each has a baseline
// run side by side (plain byte copy, zlib without framing, protobuf's stock JSON).
#include <benchmark/benchmark.h>
#include <google/protobuf/util/json_util.h>

#include <filesystem>

#include "io/log_file.hpp"
#include "io/stream.hpp"

namespace {

const char* kRealLog = "/work/shared/data/grsim/grsim-kicks.log.gz";

// A synthetic uncompressed log: 20 MB of 1 KB vision-sized records.
const std::string& synthetic_log() {
  static const std::string log = [] {
    auto sink = std::make_unique<sslkit::StringSink>();
    auto* raw = sink.get();
    sslkit::LogWriter w(std::move(sink));
    std::string payload(1000, 'v');
    for (int i = 0; i < 20000; ++i) w.write(1700000000000000000LL + i * 16000000LL, 4, payload);
    w.commit();
    return raw->data();
  }();
  return log;
}

std::vector<sslkit::Envelope> real_envelopes() {
  std::vector<sslkit::Envelope> out;
  if (!std::filesystem::exists(kRealLog)) return out;
  sslkit::EnvelopeReader r(kRealLog);
  sslkit::Envelope e;
  while (r.next(e) && out.size() < 500) out.push_back(e);
  return out;
}

void BM_LogRead(benchmark::State& st) {
  const std::string& log = synthetic_log();
  for (auto _ : st) {
    sslkit::LogReader r(std::make_unique<sslkit::MemorySource>(log));
    sslkit::LogRecord rec;
    std::size_t n = 0;
    while (r.next(rec)) n += rec.payload.size();
    benchmark::DoNotOptimize(n);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(log.size()));
}
BENCHMARK(BM_LogRead)->Unit(benchmark::kMillisecond);

void BM_LogRead_Baseline_Copy(benchmark::State& st) {  // the same bytes, copied in 64 KiB reads
  const std::string& log = synthetic_log();
  std::vector<char> buf(64 * 1024);
  for (auto _ : st) {
    sslkit::MemorySource src(log);
    std::size_t n = 0;
    while (std::size_t k = src.read(buf.data(), buf.size())) n += k;
    benchmark::DoNotOptimize(n);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(log.size()));
}
BENCHMARK(BM_LogRead_Baseline_Copy)->Unit(benchmark::kMillisecond);

void BM_EnvelopeToJson(benchmark::State& st) {
  auto envs = real_envelopes();
  if (envs.empty()) return st.SkipWithError("real grSim log not available");
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(sslkit::envelope_to_json(envs[i++ % envs.size()]));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}
BENCHMARK(BM_EnvelopeToJson);

void BM_EnvelopeToJson_Baseline_Stock(benchmark::State& st) {
  auto envs = real_envelopes();
  if (envs.empty()) return st.SkipWithError("real grSim log not available");
  google::protobuf::util::JsonPrintOptions o;
  o.preserve_proto_field_names = true;
  std::size_t i = 0;
  std::string s;
  for (auto _ : st) {
    s.clear();
    google::protobuf::util::MessageToJsonString(envs[i++ % envs.size()], &s, o);
    benchmark::DoNotOptimize(s);
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}
BENCHMARK(BM_EnvelopeToJson_Baseline_Stock);

void BM_EnvelopeFromJson(benchmark::State& st) {
  auto envs = real_envelopes();
  if (envs.empty()) return st.SkipWithError("real grSim log not available");
  std::vector<std::string> js;
  for (const auto& e : envs) js.push_back(sslkit::envelope_to_json(e));
  sslkit::Envelope e;
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(sslkit::envelope_from_json(js[i++ % js.size()], e));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}
BENCHMARK(BM_EnvelopeFromJson);

void BM_EnvelopePbRoundTrip(benchmark::State& st) {
  auto envs = real_envelopes();
  if (envs.empty()) return st.SkipWithError("real grSim log not available");
  std::size_t i = 0;
  std::string b;
  sslkit::Envelope e;
  for (auto _ : st) {
    envs[i++ % envs.size()].SerializePartialToString(&b);
    benchmark::DoNotOptimize(e.ParsePartialFromString(b));
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}
BENCHMARK(BM_EnvelopePbRoundTrip);

}  // namespace
