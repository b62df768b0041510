#include "keys/key.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace abrods {

void scene_fail(const std::string& message) { throw SceneError(message); }

std::string shown_value(const std::string& text) {
  constexpr size_t kShown = 80;
  if (text.size() <= kShown) return text;
  return text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string text;
  for (int digits = 1; digits <= 17; ++digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    text = os.str();
    // 100 rather than 1e+02; exponents only for large and small numbers.
    const auto e = text.find('e');
    if (e != std::string::npos && std::abs(std::atoi(text.c_str() + e + 1)) < 6 && digits < 17)
      continue;
    if (std::strtod(text.c_str(), nullptr) == v) break;
  }
  // 1e+07 -> 1e7, 2.5e-05 -> 2.5e-5: as a person writes it.
  const auto e = text.find('e');
  if (e != std::string::npos) {
    std::string mantissa = text.substr(0, e), exponent = text.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '+' || exponent[0] == '-') exponent.erase(0, 1);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    text = mantissa + "e" + (negative ? "-" : "") + exponent;
  }
  return text;
}

Key Key::number(std::string name, std::string unit, std::string def, std::string help) {
  return Key(std::move(name), Type::kNumber, std::move(unit), std::move(def), std::move(help));
}
Key Key::integer(std::string name, std::string unit, std::string def, std::string help) {
  return Key(std::move(name), Type::kInteger, std::move(unit), std::move(def), std::move(help));
}
Key Key::flag(std::string name, std::string def, std::string help) {
  return Key(std::move(name), Type::kFlag, "", std::move(def), std::move(help));
}
Key Key::text(std::string name, std::string def, std::string help) {
  return Key(std::move(name), Type::kText, "", std::move(def), std::move(help));
}
Key Key::choice(std::string name, std::vector<std::string> choices, std::string def,
                std::string help) {
  Key k(std::move(name), Type::kChoice, "", std::move(def), std::move(help));
  k.choices_ = std::move(choices);
  return k;
}

const char* Key::type_name() const {
  switch (type_) {
    case Type::kNumber:
      return "number";
    case Type::kInteger:
      return "integer";
    case Type::kFlag:
      return "flag";
    case Type::kText:
      return "text";
    case Type::kChoice:
      return "choice";
  }
  return "";
}

namespace {

// Integer bounds as integers; the largest seed is 2^64 - 1, which a double
// rounds up to 2^64.
std::string bound_text(double x, bool integer) {
  if (!integer) return number_text(x);
  if (x >= 1.8446744073709552e19) return "18446744073709551615";
  std::ostringstream os;
  os.precision(0);
  os << std::fixed << x;
  return os.str();
}

}  // namespace

std::string Key::range_text() const {
  std::ostringstream os;
  const bool whole = type_ == Type::kInteger;
  auto number_text = [whole](double x) { return bound_text(x, whole); };
  const std::string unit = unit_.empty() || unit_ == "1" ? "" : " " + unit_;
  const std::string shortname = name_.substr(name_.rfind('.') + 1);
  if (type_ == Type::kChoice) {
    for (size_t k = 0; k < choices_.size(); ++k) os << (k ? " | " : "") << choices_[k];
  } else if (type_ == Type::kFlag) {
    os << "true | false";
  } else if (lo_ && hi_ && !lo_open_ && !hi_open_) {
    os << number_text(*lo_) << " to " << number_text(*hi_) << unit;
  } else if (lo_ && hi_) {
    os << number_text(*lo_) << (lo_open_ ? " < " : " <= ") << shortname
       << (hi_open_ ? " < " : " <= ") << number_text(*hi_) << unit;
  } else if (lo_) {
    os << shortname << (lo_open_ ? " > " : " >= ") << number_text(*lo_) << unit;
  } else if (hi_) {
    os << shortname << (hi_open_ ? " < " : " <= ") << number_text(*hi_) << unit;
  }
  for (const auto& w : words_) os << ", or " << w.first;
  if (!note_.empty()) os << (os.tellp() > 0 ? " (" : "(") << note_ << ")";
  return os.str();
}

namespace {

// Decimal numbers only, as a person writes them: strtod alone would also take
// hex ("0x1p-2"), "nan", "infinity" and leading spaces.
bool decimal_text(const std::string& t) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  const size_t int_digits = t.find_first_not_of("0123456789", i);
  size_t j = int_digits == std::string::npos ? t.size() : int_digits;
  bool digits = j > i;
  if (j < t.size() && t[j] == '.') {
    const size_t f = t.find_first_not_of("0123456789", j + 1);
    const size_t end = f == std::string::npos ? t.size() : f;
    digits = digits || end > j + 1;
    j = end;
  }
  if (!digits) return false;
  if (j < t.size() && (t[j] == 'e' || t[j] == 'E')) {
    size_t k = j + 1;
    if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
    const size_t f = t.find_first_not_of("0123456789", k);
    const size_t end = f == std::string::npos ? t.size() : f;
    if (end == k) return false;
    j = end;
  }
  return j == t.size();
}

enum class Parsed { kOk, kNotNumber, kOutOfRange };

Parsed parse_double(const std::string& text, double& out) {
  if (!decimal_text(text)) return Parsed::kNotNumber;
  errno = 0;
  out = std::strtod(text.c_str(), nullptr);
  // Beyond a double's range (1e999) or below its smallest normal (1e-320):
  // a number, but none that any key takes.
  return errno == ERANGE ? Parsed::kOutOfRange : Parsed::kOk;
}

}  // namespace

KeyValue Key::parse(const std::string& flag, const std::string& text) const {
  KeyValue v;
  v.text = text;
  auto out_of_range = [&](const std::string& shown) {
    scene_fail("--" + flag + " = " + shown + " is out of range: " + range_text());
  };
  switch (type_) {
    case Type::kText:
      return v;
    case Type::kChoice:
      // Its index too: a choice is stored as an enum, never compared as text.
      for (size_t c = 0; c < choices_.size(); ++c)
        if (choices_[c] == text) {
          v.integer = static_cast<long long>(c);
          return v;
        }
      scene_fail("--" + flag + " = '" + shown_value(text) + "' is not a choice: use " +
                 range_text());
    case Type::kFlag:
      if (text == "true" || text == "1" || text == "yes" || text == "on") {
        v.flag = true;
      } else if (text == "false" || text == "0" || text == "no" || text == "off") {
        v.flag = false;
      } else {
        scene_fail("--" + flag + " = '" + shown_value(text) + "' is invalid: use true or false");
      }
      return v;
    case Type::kInteger: {
      // Read ourselves: strtoull would wrap "-1" round to a huge number.
      const bool negative = !text.empty() && text[0] == '-';
      const std::string digits = negative ? text.substr(1) : text;
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        scene_fail("--" + flag + " = '" + shown_value(text) +
                   "' is invalid: give a whole number, " + range_text());
      errno = 0;
      const unsigned long long magnitude = std::strtoull(digits.c_str(), nullptr, 10);
      const long double x = negative ? -static_cast<long double>(magnitude) : magnitude;
      if (errno == ERANGE || (lo_ && x < static_cast<long double>(*lo_)) ||
          (hi_ && x > static_cast<long double>(*hi_)) ||
          (negative && magnitude > uint64_t(std::numeric_limits<long long>::max())))
        out_of_range(shown_value(text));
      v.unsigned_integer = negative ? 0 : magnitude;
      v.integer = negative ? -static_cast<long long>(magnitude) : static_cast<long long>(magnitude);
      v.number = double(x);
      return v;
    }
    case Type::kNumber: {
      for (const auto& w : words_)
        if (text == w.first || (w.first == "inf" && text == "infinity")) {
          v.number = w.second;
          return v;
        }
      const Parsed parsed = parse_double(text, v.number);
      if (parsed == Parsed::kOutOfRange) out_of_range(shown_value(text));
      if (parsed == Parsed::kNotNumber) {
        std::string expect = unit_.empty() || unit_ == "1" ? "a number" : unit_;
        for (const auto& w : words_) expect += ", or " + w.first;
        scene_fail("--" + flag + " = '" + shown_value(text) + "' is not a number: give " + expect);
      }
      const double x = v.number;
      const bool ok = std::isfinite(x) && (!lo_ || (lo_open_ ? x > *lo_ : x >= *lo_)) &&
                      (!hi_ || (hi_open_ ? x < *hi_ : x <= *hi_));
      if (!ok) out_of_range(shown_value(text));
      return v;
    }
  }
  return v;
}

void Key::apply(Scene& scene, const KeyValue& v) const {
  if (set_scene_) set_scene_(scene, v);
}

void Key::apply(SpeciesDef& species, const KeyValue& v) const {
  if (set_species_) set_species_(species, v);
}

}  // namespace abrods
