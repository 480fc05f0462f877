#pragma once
// Typed, checked reading of YAML parameter files. Every value is read
// through a YamlNode, which knows the file it came from and its field path
// from the document root (`links.calf.mass_kg`,
// `environment.ground[1].height_m`), so that every error it throws names
// the file, the field and what was expected:
//
//   data/leg.yaml: links.calf.mass_kg: expected a number > 0 in kg, got -1 (line 12)
//   data/leg.yaml: links.calf: unknown field 'mas_kg'; did you mean 'mass_kg'?
//   run.yaml: environment.kind: expected one of free, stance-force, ground, got 'grund'
//
// Typical use, in a loader:
//
//   const YamlNode root = YamlNode::LoadFile(path);
//   root.CheckKeys({"name", "links", "torque_limit_Nm"});
//   const double m = root.Required("links").Required("calf").Required("mass_kg").Positive("kg");
//
// Common mistakes: forgetting CheckKeys() on a map lets a misspelt optional
// key (`dampnig_N_s_per_m`) fall back to its default silently, which in a
// gains file is dangerous; call it on every map a loader reads.
//
// All errors are vic::io::InputError. Nothing here prints or exits.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "vic/types.h"

namespace vic::io {

class YamlNode {
 public:
  /// Reads and parses `path` (ReadInputFile, at most
  /// limits::kMaxYamlFileBytes). Throws InputError if the file cannot be
  /// read, is too large, is not well-formed YAML (the message gives
  /// yaml-cpp's reason with line and column) or holds more than one document.
  static YamlNode LoadFile(const std::string& path);

  /// Parses `text`, which must hold at most one YAML document (a second one
  /// after `---` is an error, not ignored); `file` names it in error
  /// messages (may be empty).
  static YamlNode LoadString(const std::string& text, const std::string& file);

  /// A node of the document `file` at field path `path` ("" = the root).
  YamlNode(YAML::Node node, std::string file, std::string path);

  const std::string& file() const { return file_; }
  /// The field path from the root, "" for the root itself.
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsNull() const { return !node_.IsDefined() || node_.IsNull(); }

  // ---- maps ---------------------------------------------------------------

  /// Throws unless this node is a map ("expected a mapping of fields").
  void ExpectMap() const;

  /// Throws unless this node is a map whose keys are all in `allowed` and
  /// appear once each. An unknown key is reported with the closest allowed
  /// key as a suggestion ("did you mean ...?") when one is close, and the
  /// list of allowed keys.
  void CheckKeys(std::initializer_list<const char*> allowed) const;
  void CheckKeys(const std::vector<std::string>& allowed) const;

  /// True if this map has `key` (with any value, null included).
  bool Has(const std::string& key) const;

  /// The value of `key`; throws "missing field" if absent or null.
  YamlNode Required(const std::string& key) const;

  /// The value of `key`, or nothing if absent or null.
  std::optional<YamlNode> Optional(const std::string& key) const;

  // ---- sequences ----------------------------------------------------------

  /// The elements of a sequence (field paths `path[i]`); throws unless this
  /// node is a sequence, or if it has fewer than `min_size` elements.
  std::vector<YamlNode> Elements(std::size_t min_size = 0) const;

  // ---- scalars ------------------------------------------------------------
  // `unit` appears in the message ("expected a number > 0 in kg"); pass ""
  // for a dimensionless value.

  /// A finite number.
  double Number(const std::string& unit) const;
  /// A finite number > 0.
  double Positive(const std::string& unit) const;
  /// A finite number >= 0.
  double NonNegative(const std::string& unit) const;
  /// A number > 0, where `.inf` is allowed and means "no limit".
  double PositiveOrInfinity(const std::string& unit) const;
  /// A non-negative integer (a seed, a count).
  std::uint64_t Unsigned() const;
  /// true/false (also yes/no, on/off).
  bool Bool() const;
  /// A scalar, as written.
  std::string String() const;
  /// A scalar that names something (a leg, a scenario, a problem), safe to
  /// print on a terminal: control characters (an escape sequence) are
  /// written as \xNN.
  std::string Name() const;
  /// One of `choices`, as written; otherwise "expected one of a, b, c, got 'x'".
  std::string OneOf(const std::vector<std::string>& choices) const;

  // ---- vectors and matrices -----------------------------------------------

  /// A list of exactly 3 finite numbers.
  Vector3d Vector3(const std::string& unit) const;
  /// A 3x3 matrix as a list of 3 rows of 3 finite numbers.
  Matrix3d Matrix3(const std::string& unit) const;
  /// A scalar s (= s I), a list of 3 numbers (a diagonal) or a 3x3 list of rows.
  Matrix3d ScalarDiagonalOrMatrix3(const std::string& unit) const;

  // ---- errors -------------------------------------------------------------

  /// Throws InputError(file, path, message + " (line L, column C)").
  [[noreturn]] void Fail(const std::string& message) const;

  /// How the value reads in a message: "-1", "'grund'", "a list", "a mapping", "nothing".
  std::string Describe() const;

  /// The field path of `key` in this map: "links" + "calf" = "links.calf".
  std::string ChildPath(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// `reference` resolved against the directory of `including_file`: a
/// relative path inside a YAML file means "beside this file", not "in the
/// current directory". Absolute references are returned unchanged.
std::string ResolveIncludePath(const std::string& including_file, const std::string& reference);

/// The edits (insertions, deletions, substitutions) from `a` to `b`.
std::size_t EditDistance(const std::string& a, const std::string& b);

/// The member of `choices` nearest to `word` (edit distance at most about a
/// third of its length, or `word` is a prefix up to a unit suffix, "mass" ->
/// "mass_kg"); empty if none is close.
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& choices);

/// The shortest decimal text that reads back as exactly `value`, as a user
/// types it: plain decimal from 0.0001 to below 1e16 ("500", "0.15",
/// "-0.0002"), else mantissa and exponent ("1e-5", "2.5e20"); ".inf",
/// "-.inf", ".nan". For files that must round-trip.
std::string FormatYamlNumber(double value);

/// `text` as a double-quoted YAML string (backslash and quote escaped).
std::string QuoteYamlString(const std::string& text);

}  // namespace vic::io
