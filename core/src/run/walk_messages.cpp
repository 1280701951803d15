#include "leggen/run/walk_messages.h"

#include <cstring>
#include <stdexcept>

#include "run/worker_protocol.h"

namespace leggen {
namespace {

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads the message front to back; any read past its end is a damaged message.
class Reader {
 public:
  Reader(const std::string& bytes, const char* what) : m_bytes(bytes), m_what(what) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, m_bytes.data() + m_at, sizeof(T));
    m_at += sizeof(T);
    return value;
  }
  std::string text(std::size_t n) {
    need(n);
    std::string s = m_bytes.substr(m_at, n);
    m_at += n;
    return s;
  }
  void end() const {
    if (m_at != m_bytes.size()) fail("bytes left over");
  }

 private:
  void need(std::size_t n) const {
    if (m_bytes.size() - m_at < n) fail("cut short");
  }
  [[noreturn]] void fail(const char* why) const {
    throw std::runtime_error(std::string("not a ") + m_what + " message (" + why + ", " +
                             std::to_string(m_bytes.size()) + " bytes)");
  }
  const std::string& m_bytes;
  const char* m_what;
  std::size_t m_at = 0;
};

}  // namespace

std::string encodeWalkMessage(std::uint64_t setupId, const std::vector<double>& genes) {
  std::string out;
  out.reserve(12 + 8 * genes.size());
  put<std::uint64_t>(out, setupId);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(genes.size()));
  for (double g : genes) put<double>(out, g);
  return out;
}

void decodeWalkMessage(const std::string& bytes, std::uint64_t& setupId, std::vector<double>& genes) {
  Reader in(bytes, "walk");
  setupId = in.get<std::uint64_t>();
  const std::uint32_t n = in.get<std::uint32_t>();
  if (bytes.size() != 12 + 8 * std::size_t(n)) in.text(bytes.size() + 1);  // the count lies: fails
  genes.resize(n);
  for (double& g : genes) g = in.get<double>();
  in.end();
}

std::string encodeResultMessage(const WalkResult& r) {
  std::string out;
  put<std::uint8_t>(out, static_cast<std::uint8_t>(r.outcome));
  for (double v : {r.distance, r.instability, r.contacts, r.fitness, r.simulatedTime}) put<double>(out, v);
  put<std::int64_t>(out, r.samples);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(r.reason.size()));
  out += r.reason;
  return out;
}

WalkResult decodeResultMessage(const std::string& bytes) {
  Reader in(bytes, "walk result");
  WalkResult r;
  const std::uint8_t outcome = in.get<std::uint8_t>();
  if (outcome > static_cast<std::uint8_t>(WalkOutcome::Crashed))
    throw std::runtime_error("not a walk result message (outcome " + std::to_string(outcome) + ")");
  r.outcome = static_cast<WalkOutcome>(outcome);
  for (double* v : {&r.distance, &r.instability, &r.contacts, &r.fitness, &r.simulatedTime})
    *v = in.get<double>();
  r.samples = static_cast<long>(in.get<std::int64_t>());
  r.reason = in.text(in.get<std::uint32_t>());
  in.end();
  return r;
}

std::string encodeSetupMessage(const WalkSetup& setup) { return run::encodeSetup(setup); }
WalkSetup decodeSetupMessage(const std::string& text) { return run::decodeSetup(text); }
WalkResult crashedWalkResult(const std::string& reason, double failureFitness) {
  return run::crashedWalk(reason, failureFitness);
}

}  // namespace leggen
