// Helpers shared by the fuzz targets (docs/fuzzing.md).
//
// A target feeds its input to a loader and lets only the loader's documented failure through
// (leggen::InputError for user files): any other exception is reported here with its type and
// message, then aborts, which libFuzzer records as a crash. Crashes, sanitizer reports, hangs and
// unbounded memory are caught by libFuzzer itself.
#pragma once

#include <cxxabi.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "leggen/common/error.h"

namespace leggen::fuzz {

/// The input as text.
inline std::string textOf(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Reports a broken expectation of the target (not an exception) and aborts.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz target: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline std::string demangled(const char* name) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> out(abi::__cxa_demangle(name, nullptr, nullptr, &status), std::free);
  return status == 0 && out ? out.get() : name;
}

/// Runs `f`. Returns true when it returned, false when it threw `Allowed` (the documented
/// failure); any other exception aborts with its type and message.
template <class Allowed = InputError, class F>
bool allowOnly(const char* what, F&& f) {
  try {
    f();
    return true;
  } catch (const Allowed&) {
    return false;
  } catch (const std::exception& e) {
    fail(std::string(what) + " threw " + demangled(typeid(e).name()) + " (only " +
         demangled(typeid(Allowed).name()) + " is allowed): " + e.what());
  } catch (...) {
    fail(std::string(what) + " threw something that is not a std::exception");
  }
}

/// A folder of this process's own under $LEGGEN_FUZZ_SCRATCH (scripts/fuzz.sh sets it), else
/// /dev/shm, else /tmp; made on first use and removed when the process exits normally.
inline const std::string& scratchDir() {
  struct Scratch {
    std::string dir;
    Scratch() {
      namespace fs = std::filesystem;
      std::error_code error;
      const char* scratch = std::getenv("LEGGEN_FUZZ_SCRATCH");
      fs::path base = scratch && *scratch ? scratch : "/dev/shm";
      if (!fs::is_directory(base, error)) base = "/tmp";
      dir = (base / ("leggen-fuzz-" + std::to_string(::getpid()))).string();
      fs::remove_all(dir, error);
      fs::create_directories(dir);
    }
    ~Scratch() {
      std::error_code error;
      std::filesystem::remove_all(dir, error);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

/// Writes `bytes` to `path`, replacing it.
inline void writeFile(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) fail("cannot write " + path);
}

/// Appends `bytes` to `path`.
inline void appendFile(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) fail("cannot append to " + path);
}

inline void removeFile(const std::string& path) {
  std::error_code error;
  std::filesystem::remove(path, error);
}

/// `text` cut at every `separator` (which is not kept).
inline std::vector<std::string_view> splitAt(std::string_view text, std::string_view separator) {
  std::vector<std::string_view> parts;
  while (true) {
    const std::size_t at = text.find(separator);
    parts.push_back(text.substr(0, at));
    if (at == std::string_view::npos) return parts;
    text.remove_prefix(at + separator.size());
  }
}

}  // namespace leggen::fuzz
