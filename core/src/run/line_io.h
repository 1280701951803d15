// Reading and writing the worker protocol's lines on pipes (worker_protocol.h).
#pragma once

#include <string>

namespace leggen::run {

/// Writes all of `text`; false if the reader has gone (EPIPE) or another error occurred.
bool writeAll(int fd, const std::string& text);
/// Reads what is available into `pending`; false at end of file or on error.
bool readSome(int fd, std::string& pending);
/// Takes one whole line (without its newline) out of `pending`, if there is one.
bool takeLine(std::string& pending, std::string& line);
/// Blocks until a whole line arrives; false at end of file.
bool readLine(int fd, std::string& pending, std::string& line);

}  // namespace leggen::run
