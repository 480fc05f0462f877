#include "vic/io/yaml_util.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "vic/io/input_error.h"
#include "vic/io/input_file.h"
#include "vic/limits.h"

namespace vic::io {
namespace {

// Longest scalar quoted back in a message; longer ones are cut.
constexpr std::size_t kMaxQuotedChars = 40;

std::string Quoted(const std::string& s) {
  if (s.size() <= kMaxQuotedChars) return "'" + s + "'";
  return "'" + s.substr(0, kMaxQuotedChars) + "...'";
}

std::string WithUnit(const std::string& what, const std::string& unit) {
  return unit.empty() ? what : what + " in " + unit;
}

std::string Join(const std::vector<std::string>& words, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? sep : "") + words[i];
  return out;
}

std::string LowerCase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Why a scalar that reads as a decimal number is still no double: beyond
// about 1.8e308 in magnitude, or so close to 0 that it underflows. "" when
// neither (not a number at all, or a fine one).
std::string RangeProblem(const YAML::Node& node) {
  if (!node.IsScalar()) return "";
  const std::string& text = node.Scalar();
  if (text.empty()) return "";
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno != ERANGE) return "";
  char bound[32];
  if (std::abs(v) <= DBL_MIN) {
    std::snprintf(bound, sizeof bound, "%g", DBL_MIN);
    return std::string(
               " (too close to 0: it underflows a double, whose smallest normal value is ") +
           bound + "; write 0 if 0 is meant)";
  }
  std::snprintf(bound, sizeof bound, "%g", DBL_MAX);
  return std::string(" (out of range: a double holds at most about ") + bound + ")";
}

// Parses a scalar as a double (yaml-cpp's own reading: decimal, exponent,
// .inf, .nan); false if it is not a number, or one a double cannot hold
// (the stream reads 1e-400 as 0 without a word: RangeProblem says why).
bool ScalarToDouble(const YAML::Node& node, double* out) {
  if (!node.IsScalar()) return false;
  return YAML::convert<double>::decode(node, *out) && RangeProblem(node).empty();
}

// Counts the documents of a YAML text, stopping at `cap`. YAML::LoadAll
// is not used for this: on some malformed inputs (found by fuzz/) yaml-cpp
// 0.7's LoadAll loops for ever, its parser reporting one more empty
// document without consuming input; a bounded count cannot hang.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_ == 1) second_ = mark;
    ++documents_;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  int documents() const { return documents_; }
  const YAML::Mark& second() const { return second_; }

 private:
  int documents_ = 0;
  YAML::Mark second_ = YAML::Mark::null_mark();
};

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlNode YamlNode::LoadFile(const std::string& path) {
  return LoadString(ReadInputFile(path, limits::kMaxYamlFileBytes, "YAML"), path);
}

YamlNode YamlNode::LoadString(const std::string& text, const std::string& file) {
  try {
    // LoadAll, not Load: Load reads the first document and drops the rest,
    // so a second document (`---` and more fields) would be ignored silently.
    // The first document, then whether a second one follows (at most two
    // documents are looked at, see DocumentCounter).
    const YAML::Node first = YAML::Load(text);
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentCounter counter;
    for (int k = 0; k < 2 && parser.HandleNextDocument(counter); ++k) {
    }
    if (counter.documents() > 1) {
      const YAML::Mark mark = counter.second();
      std::ostringstream m;
      m << "holds more than one YAML document (separated by '---'), expected one";
      if (mark.line >= 0) m << "; the second starts at line " << mark.line + 1;
      throw InputError(file, "", m.str());
    }
    return YamlNode(first, file, "");
  } catch (const YAML::DeepRecursion& e) {
    std::ostringstream m;
    m << "nested too deeply: more than " << e.depth() << " levels of lists or maps";
    if (e.mark.line >= 0) m << " at line " << e.mark.line + 1 << ", column " << e.mark.column + 1;
    m << " (the YAML reader's limit); the formats of vic need a few";
    throw InputError(file, "", m.str());
  } catch (const YAML::Exception& e) {
    std::ostringstream m;
    m << "malformed YAML";
    if (e.mark.line >= 0) m << " at line " << e.mark.line + 1 << ", column " << e.mark.column + 1;
    m << ": " << e.msg;
    throw InputError(file, "", m.str());
  }
}

std::string YamlNode::ChildPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlNode::Describe() const {
  if (IsNull()) return "nothing";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  if (node_.IsMap()) return "a mapping";
  // A number as written ("got -1"), anything else quoted ("got 'grund'").
  double v = 0.0;
  if (ScalarToDouble(node_, &v) && node_.Scalar().size() <= kMaxQuotedChars) return node_.Scalar();
  return Quoted(node_.Scalar());
}

void YamlNode::Fail(const std::string& message) const {
  std::ostringstream m;
  m << message;
  const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  if (mark.line >= 0) m << " (line " << mark.line + 1 << ", column " << mark.column + 1 << ")";
  throw InputError(file_, path_, m.str());
}

void YamlNode::ExpectMap() const {
  if (node_.IsMap()) return;
  if (path_.empty() && IsNull())
    Fail("expected a mapping of fields (key: value), got an empty document");
  Fail("expected a mapping of fields (key: value), got " + Describe());
}

void YamlNode::CheckKeys(std::initializer_list<const char*> allowed) const {
  CheckKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlNode::CheckKeys(const std::vector<std::string>& allowed) const {
  ExpectMap();
  std::map<std::string, int> seen;
  for (const auto& entry : node_) {
    const YamlNode key(entry.first, file_, path_);
    if (!entry.first.IsScalar()) key.Fail("expected a field name, got " + key.Describe());
    const std::string name = entry.first.Scalar();
    const YamlNode at(entry.first, file_, ChildPath(name));
    if (++seen[name] > 1) at.Fail("field given twice");
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message = "unknown field " + Quoted(name);
    const std::string suggestion = ClosestMatch(name, allowed);
    if (!suggestion.empty()) message += "; did you mean " + Quoted(suggestion) + "?";
    message += " (allowed here: " + Join(allowed, ", ") + ")";
    at.Fail(message);
  }
}

bool YamlNode::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::optional<YamlNode> YamlNode::Optional(const std::string& key) const {
  ExpectMap();
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return YamlNode(child, file_, ChildPath(key));
}

YamlNode YamlNode::Required(const std::string& key) const {
  ExpectMap();
  const YAML::Node child = node_[key];
  if (!child.IsDefined()) {
    // The mark of the map that lacks it: where the user has to add it.
    YamlNode(node_, file_, ChildPath(key)).Fail("missing field");
  }
  const YamlNode out(child, file_, ChildPath(key));
  if (child.IsNull()) out.Fail("missing value");
  return out;
}

std::vector<YamlNode> YamlNode::Elements(std::size_t min_size) const {
  if (!node_.IsSequence()) Fail("expected a list, got " + Describe());
  if (node_.size() < min_size) {
    Fail("expected a list of at least " + std::to_string(min_size) + " entries, got " +
         std::to_string(node_.size()));
  }
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

double YamlNode::Number(const std::string& unit) const {
  double v = 0.0;
  if (!ScalarToDouble(node_, &v) || !std::isfinite(v)) {
    Fail("expected " + WithUnit("a finite number", unit) + ", got " + Describe() +
         RangeProblem(node_));
  }
  return v;
}

double YamlNode::Positive(const std::string& unit) const {
  double v = 0.0;
  if (!ScalarToDouble(node_, &v) || !std::isfinite(v) || !(v > 0.0)) {
    Fail("expected " + WithUnit("a number > 0", unit) + ", got " + Describe() +
         RangeProblem(node_));
  }
  return v;
}

double YamlNode::NonNegative(const std::string& unit) const {
  double v = 0.0;
  if (!ScalarToDouble(node_, &v) || !std::isfinite(v) || !(v >= 0.0)) {
    Fail("expected " + WithUnit("a number >= 0", unit) + ", got " + Describe() +
         RangeProblem(node_));
  }
  return v;
}

double YamlNode::PositiveOrInfinity(const std::string& unit) const {
  double v = 0.0;
  if (!ScalarToDouble(node_, &v) || std::isnan(v) || !(v > 0.0)) {
    Fail("expected " + WithUnit("a number > 0", unit) + " (or .inf for none), got " + Describe() +
         RangeProblem(node_));
  }
  return v;
}

std::uint64_t YamlNode::Unsigned() const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  const bool digits =
      !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(s.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE) Fail("expected a whole number >= 0, got " + Describe());
  return static_cast<std::uint64_t>(v);
}

bool YamlNode::Bool() const {
  bool v = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, v)) {
    Fail("expected true or false, got " + Describe());
  }
  return v;
}

std::string YamlNode::String() const {
  if (!node_.IsScalar()) Fail("expected text, got " + Describe());
  return node_.Scalar();
}

std::string YamlNode::Name() const {
  std::string out;
  for (const char c : String()) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

std::string YamlNode::OneOf(const std::vector<std::string>& choices) const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  if (node_.IsScalar() && std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string message = "expected one of " + Join(choices, ", ") + ", got " + Describe();
  const std::string suggestion = node_.IsScalar() ? ClosestMatch(s, choices) : std::string();
  if (!suggestion.empty()) message += "; did you mean " + Quoted(suggestion) + "?";
  Fail(message);
}

Vector3d YamlNode::Vector3(const std::string& unit) const {
  if (!node_.IsSequence() || node_.size() != 3) {
    Fail("expected " + WithUnit("a list of 3 numbers", unit) + ", got " + Describe());
  }
  const std::vector<YamlNode> e = Elements();
  return Vector3d(e[0].Number(unit), e[1].Number(unit), e[2].Number(unit));
}

Matrix3d YamlNode::Matrix3(const std::string& unit) const {
  const std::string expected = WithUnit("a 3x3 matrix as a list of 3 rows of 3 numbers", unit);
  if (!node_.IsSequence() || node_.size() != 3)
    Fail("expected " + expected + ", got " + Describe());
  Matrix3d out;
  const std::vector<YamlNode> rows = Elements();
  for (int i = 0; i < 3; ++i) {
    if (!rows[i].IsSequence() || rows[i].node().size() != 3) {
      rows[i].Fail("expected a row of 3 numbers, got " + rows[i].Describe());
    }
    out.row(i) = rows[i].Vector3(unit).transpose();
  }
  return out;
}

Matrix3d YamlNode::ScalarDiagonalOrMatrix3(const std::string& unit) const {
  if (node_.IsScalar()) return Number(unit) * Matrix3d::Identity();
  if (node_.IsSequence() && node_.size() == 3 && node_[0].IsSequence()) return Matrix3(unit);
  if (node_.IsSequence() && node_.size() == 3) return Vector3(unit).asDiagonal();
  Fail("expected " + WithUnit("a number, a list of 3 (the diagonal) or a 3x3 list of rows", unit) +
       ", got " + Describe());
}

std::string ResolveIncludePath(const std::string& including_file, const std::string& reference) {
  const std::filesystem::path ref(reference);
  if (ref.is_absolute() || including_file.empty()) return reference;
  return (std::filesystem::path(including_file).parent_path() / ref).lexically_normal().string();
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({up + 1, row[j - 1] + 1, substitute});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& choices) {
  const std::string w = LowerCase(word);
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& c : choices) {
    const std::string lc = LowerCase(c);
    // "mass" for "mass_kg": the unit suffix left off.
    if (!w.empty() && lc.size() > w.size() && lc.compare(0, w.size(), w) == 0 &&
        lc[w.size()] == '_') {
      return c;
    }
    const std::size_t d = EditDistance(w, lc);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // Close enough to be a typo: about one edit in three characters.
  const std::size_t tolerated = std::max<std::size_t>(1, w.size() / 3);
  return best_distance <= tolerated ? best : std::string();
}

std::string FormatYamlNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  // The fewest significant digits that read back as `value`.
  char sci[40];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(sci, sizeof sci, "%.*e", digits - 1, value);
    if (std::strtod(sci, nullptr) == value) break;
  }
  if (digits == 17) std::snprintf(sci, sizeof sci, "%.16e", value);
  const char* e = std::strchr(sci, 'e');
  const int exponent = std::atoi(e + 1);
  // Those digits in plain decimal where a user writes it so (0.0001 to
  // below 1e16: 500, 0.15, 20000), else as mantissa and exponent (1e-5).
  if (exponent >= -4 && exponent < 16) {
    char plain[48];
    std::snprintf(plain, sizeof plain, "%.*f", std::max(0, digits - 1 - exponent), value);
    if (std::strtod(plain, nullptr) == value) return plain;
  }
  return std::string(sci, static_cast<std::size_t>(e - sci)) + "e" + std::to_string(exponent);
}

std::string QuoteYamlString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace vic::io
