// Small helpers for writing XML by hand: escaped text and numbers in their shortest exact form.
#pragma once

#include <charconv>
#include <string>

#include "leggen/export/robot_tree.h"

namespace leggen::detail {

inline std::string xmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

inline std::string xmlNumber(double value) {
  if (value == 0.0) return "0";  // and never "-0"
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

inline std::string xmlVector(const ExportVec& v) {
  return xmlNumber(v[0]) + " " + xmlNumber(v[1]) + " " + xmlNumber(v[2]);
}

}  // namespace leggen::detail
