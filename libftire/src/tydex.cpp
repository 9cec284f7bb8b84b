// TYDEX measurement files (ftire/tydex.h, docs/tydex.md).
#include "ftire/tydex.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ftire/atomic_file.h"
#include "ftire/error.h"

namespace ftire {

namespace {

struct Token {
  std::string text;
  int column = 0;  // 1-based
};

std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    out.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return out;
}

std::string join(const std::vector<Token>& t, std::size_t b, std::size_t e) {
  std::string s;
  for (std::size_t i = b; i < e; ++i) {
    if (!s.empty()) s += ' ';
    s += t[i].text;
  }
  return s;
}

bool is_not_available(const std::string& s) {
  if (s.size() != 8) return false;
  static const char* k = "NOTAVAIL";
  for (int i = 0; i < 8; ++i)
    if (std::toupper(static_cast<unsigned char>(s[i])) != k[i]) return false;
  return true;
}

enum class Section { kNone, kHeader, kComments, kConstants, kChannels, kData, kEnd };

const char* section_name(Section s) {
  switch (s) {
    case Section::kHeader: return "**HEADER";
    case Section::kComments: return "**COMMENTS";
    case Section::kConstants: return "**CONSTANTS";
    case Section::kChannels: return "**MEASURCHANNELS";
    case Section::kData: return "**MEASURDATA";
    case Section::kEnd: return "**END";
    case Section::kNone: break;
  }
  return "(before **HEADER)";
}

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' ');
}

std::string dimension_units_hint(Dimension d) {
  return std::string("a unit of ") + dimension_name(d) + " (e.g. " + si_unit(d) + ")";
}

}  // namespace

std::optional<UnitConversion> tydex_unit_to_si(const std::string& unit, Dimension d) {
  if (unit == "-" || unit == "1" || unit.empty())
    return d == Dimension::kDimensionless ? std::optional<UnitConversion>(UnitConversion{})
                                          : std::nullopt;
  if (unit == "%")
    return d == Dimension::kDimensionless ? std::optional<UnitConversion>(UnitConversion{0.01, 0.0})
                                          : std::nullopt;
  if (unit == "1/min" && d == Dimension::kAngularSpeed) return tydex_unit_to_si("rpm", d);
  const QuantityParse one = parse_quantity("1 " + unit, d);
  const QuantityParse zero = parse_quantity("0 " + unit, d);
  if (!one.value_si || !zero.value_si) return std::nullopt;
  return UnitConversion{*one.value_si - *zero.value_si, *zero.value_si};
}

const TydexEntry* TydexFile::find_header(const std::string& name) const {
  for (const TydexEntry& e : header)
    if (e.name == name) return &e;
  return nullptr;
}
const TydexEntry* TydexFile::find_constant(const std::string& name) const {
  for (const TydexEntry& e : constants)
    if (e.name == name) return &e;
  return nullptr;
}
const TydexChannel* TydexFile::find_channel(const std::string& name) const {
  for (const TydexChannel& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

std::optional<double> TydexFile::constant_si(const std::string& name, Dimension d) const {
  const TydexEntry* e = find_constant(name);
  if (!e) return std::nullopt;
  const auto conv = tydex_unit_to_si(e->unit, d);
  if (!conv)
    throw InputError({label, e->line, 0}, "**CONSTANTS." + name, dimension_units_hint(d),
                     "unit '" + e->unit + "'");
  const auto v = parse_number(e->value);
  if (!v || !std::isfinite(*v))
    throw InputError({label, e->line, 0}, "**CONSTANTS." + name, "a finite number",
                     "'" + e->value + "'");
  return *v * conv->factor + conv->offset;
}

std::optional<std::string> TydexFile::constant_text(const std::string& name) const {
  const TydexEntry* e = find_constant(name);
  if (!e) return std::nullopt;
  return e->value;
}

std::optional<std::vector<double>> TydexFile::channel_si(const std::string& name,
                                                         Dimension d) const {
  const TydexChannel* c = find_channel(name);
  if (!c) return std::nullopt;
  const auto conv = tydex_unit_to_si(c->unit, d);
  if (!conv)
    throw InputError({label, c->line, 0}, "**MEASURCHANNELS." + name, dimension_units_hint(d),
                     "unit '" + c->unit + "'");
  std::vector<double> out(c->values.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = c->values[i] * conv->factor + conv->offset;  // NaN stays NaN
  return out;
}

bool looks_like_tydex(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto t = tokenize(line);
    if (t.empty()) continue;
    return t.front().text == "**HEADER";
  }
  return false;
}

TydexFile parse_tydex(const std::string& text, const std::string& label) {
  TydexFile f;
  f.label = label;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  Section sec = Section::kNone;
  std::optional<double> notavail_value;
  const auto err = [&](int column, const std::string& item, const std::string& expected,
                       const std::string& found) -> InputError {
    return InputError({label, n, column}, item, expected, found);
  };
  const auto next_section = [&](const Token& t) {
    static const std::pair<const char*, Section> kSections[] = {
        {"**HEADER", Section::kHeader},       {"**COMMENTS", Section::kComments},
        {"**CONSTANTS", Section::kConstants}, {"**MEASURCHANNELS", Section::kChannels},
        {"**MEASURDATA", Section::kData},     {"**END", Section::kEnd}};
    for (const auto& [name, s] : kSections) {
      if (t.text != name) continue;
      // order: HEADER first; COMMENTS, CONSTANTS optional; then channels, data, end
      const bool ok = (s == Section::kHeader && sec == Section::kNone) ||
                      (sec != Section::kNone && static_cast<int>(s) > static_cast<int>(sec) &&
                       (s != Section::kData || sec == Section::kChannels) &&
                       (s != Section::kEnd || sec == Section::kData));
      if (!ok)
        throw err(t.column, "section", std::string("the next section after ") + section_name(sec),
                  t.text);
      return s;
    }
    throw err(t.column, "section",
              "one of **HEADER, **COMMENTS, **CONSTANTS, **MEASURCHANNELS, **MEASURDATA, **END",
              t.text);
  };
  while (std::getline(in, line)) {
    ++n;
    const std::vector<Token> t = tokenize(line);
    if (sec == Section::kEnd) {
      if (!t.empty()) throw err(t[0].column, "**END", "nothing after **END", t[0].text);
      continue;
    }
    if (!t.empty() && t[0].text.rfind("**", 0) == 0) {
      if (t.size() > 1) throw err(t[1].column, t[0].text, "nothing after the section name", t[1].text);
      sec = next_section(t[0]);
      if (sec == Section::kData) {
        if (f.channels.empty())
          throw err(1, "**MEASURCHANNELS", "at least one channel", "none");
        f.data_line = n;
      }
      continue;
    }
    if (sec == Section::kComments) {
      std::string s = line;
      while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
      f.comments.push_back(s);
      continue;
    }
    if (t.empty()) continue;
    switch (sec) {
      case Section::kNone:
        throw err(t[0].column, "section", "**HEADER as the first line", t[0].text);
      case Section::kHeader:
      case Section::kConstants: {
        const char* s = sec == Section::kHeader ? "**HEADER." : "**CONSTANTS.";
        if (t.size() < 3)
          throw err(t[0].column, s + t[0].text, "NAME [description] UNIT VALUE",
                    std::to_string(t.size()) + " field(s)");
        TydexEntry e{t[0].text, join(t, 1, t.size() - 2), t[t.size() - 2].text, t.back().text, n};
        auto& list = sec == Section::kHeader ? f.header : f.constants;
        for (const TydexEntry& o : list)
          if (o.name == e.name)
            throw err(t[0].column, s + e.name, "a name used once",
                      "a second entry (first on line " + std::to_string(o.line) + ")");
        if (e.name == "NOTAVAIL") {
          const auto v = parse_number(e.value);
          if (!v) throw err(t.back().column, s + e.name, "a number", e.value);
          notavail_value = *v;
        }
        list.push_back(std::move(e));
        break;
      }
      case Section::kChannels: {
        // NAME description... UNIT FACTOR [OFFSET]
        std::size_t num = 0;
        while (num < 2 && t.size() - num > 2 && parse_number(t[t.size() - 1 - num].text)) ++num;
        if (num == 0 || t.size() < num + 2)
          throw err(t[0].column, "**MEASURCHANNELS." + t[0].text,
                    "NAME [description] UNIT FACTOR [OFFSET]", "'" + join(t, 0, t.size()) + "'");
        TydexChannel c;
        c.name = t[0].text;
        const std::size_t unit_at = t.size() - num - 1;
        c.unit = t[unit_at].text;
        c.description = join(t, 1, unit_at);
        c.factor = *parse_number(t[unit_at + 1].text);
        if (num == 2) c.offset = *parse_number(t[unit_at + 2].text);
        c.line = n;
        if (!(std::isfinite(c.factor) && c.factor != 0.0 && std::isfinite(c.offset)))
          throw err(t[unit_at + 1].column, "**MEASURCHANNELS." + c.name,
                    "a finite non-zero factor and a finite offset", join(t, unit_at + 1, t.size()));
        for (const TydexChannel& o : f.channels)
          if (o.name == c.name)
            throw err(t[0].column, "**MEASURCHANNELS." + c.name, "a name used once",
                      "a second channel (first on line " + std::to_string(o.line) + ")");
        f.channels.push_back(std::move(c));
        break;
      }
      case Section::kData: {
        if (t.size() != f.channels.size())
          throw err(t[0].column, "**MEASURDATA",
                    std::to_string(f.channels.size()) + " values per row (one per channel)",
                    std::to_string(t.size()));
        for (std::size_t i = 0; i < t.size(); ++i) {
          TydexChannel& c = f.channels[i];
          if (is_not_available(t[i].text)) {
            c.values.push_back(kNotAvailable);
            continue;
          }
          const auto v = parse_number(t[i].text);
          if (!v || !std::isfinite(*v))
            throw err(t[i].column, "**MEASURDATA." + c.name, "a number or NOTAVAIL", t[i].text);
          if (notavail_value && *v == *notavail_value) c.values.push_back(kNotAvailable);
          else c.values.push_back(*v * c.factor + c.offset);
        }
        break;
      }
      default:
        break;
    }
  }
  if (sec != Section::kEnd)
    throw InputError({label, n, 0}, "**END", "the file to end with **END",
                     sec == Section::kNone ? "no **HEADER" : std::string("the end of the file in ") + section_name(sec));
  if (f.samples() == 0) throw InputError({label, f.data_line, 0}, "**MEASURDATA", "at least one row", "none");
  return f;
}

TydexFile read_tydex_file(const std::string& path) { return parse_tydex(read_text_file(path), path); }

std::string format_tydex(const TydexFile& f) {
  std::ostringstream os;
  const auto entry = [&](const TydexEntry& e) {
    os << pad(e.name, 10) << pad(e.description.empty() ? "-" : e.description, 30)
       << pad(e.unit.empty() ? "-" : e.unit, 10) << e.value << '\n';
  };
  os << "**HEADER\n";
  for (const TydexEntry& e : f.header) entry(e);
  if (!f.comments.empty()) {
    os << "**COMMENTS\n";
    for (const std::string& c : f.comments) os << c << '\n';
  }
  if (!f.constants.empty()) {
    os << "**CONSTANTS\n";
    for (const TydexEntry& e : f.constants) entry(e);
  }
  os << "**MEASURCHANNELS\n";
  for (const TydexChannel& c : f.channels)
    os << pad(c.name, 10) << pad(c.description.empty() ? "-" : c.description, 30)
       << pad(c.unit.empty() ? "-" : c.unit, 10) << pad(format_number(c.factor), 10)
       << format_number(c.offset) << '\n';
  os << "**MEASURDATA\n";
  const std::size_t m = f.samples();
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < f.channels.size(); ++j) {
      const TydexChannel& c = f.channels[j];
      const double v = i < c.values.size() ? c.values[i] : kNotAvailable;
      if (j) os << ' ';
      if (std::isnan(v)) os << "NOTAVAIL";
      else {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", (v - c.offset) / c.factor);
        os << buf;
      }
    }
    os << '\n';
  }
  os << "**END\n";
  return os.str();
}

}  // namespace ftire
