// Nothing non-finite is written: nlohmann-json would write NaN and infinity as null, silently. Every
// JSON document cograsp writes passes through finite_dump, which names the first such number.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace cograsp::io {

// The path of the first non-finite number in j (e.g. "contacts[1].fN_max"), or empty.
inline std::string first_non_finite(const nlohmann::json& j, const std::string& path = "") {
  if (j.is_number_float()) return std::isfinite(j.get<double>()) ? "" : (path.empty() ? "(the value)" : path);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string p = path;
      if (!p.empty()) p.append(".");
      p.append(it.key());
      if (std::string f = first_non_finite(it.value(), p); !f.empty()) return f;
    }
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) {
      std::string p = path;
      p.append("[").append(std::to_string(i)).append("]");
      if (std::string f = first_non_finite(j[i], p); !f.empty()) return f;
    }
  return "";
}

// j.dump(2) and a newline, or std::runtime_error (an internal error) naming `what` and the number.
inline std::string finite_dump(const nlohmann::json& j, const std::string& what) {
  if (const std::string f = first_non_finite(j); !f.empty())
    throw std::runtime_error(what + ": " + f + " is not a finite number (nothing was written)");
  return j.dump(2) + "\n";
}

}  // namespace cograsp::io
