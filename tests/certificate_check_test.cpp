// Tests of io/certificate_check.h: an intact export re-checks as agreeing
// in every item; each kind of tampering (an edited or missing file, an
// edited verdict, an inflated margin, a raised eps, a swapped schedule with
// its hash updated) is a finding that names what disagrees; a file that is
// not a certificate is bad input. The export is made by `vic export`.

#include "vic/io/certificate_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "io_test_support.h"
#include "reduced_design_problem.h"
#include "test_support.h"
#include "vic/exact_certifier.h"
#include "vic/io/input_error.h"
#include "vic/io/robot_gain_table.h"
#include "vic/io/sha256.h"

namespace vic::io {
namespace {

using vic::testing::kData;
using vic::testing::ReadText;
using vic::testing::TempDir;
using vic::testing::WriteText;

// The first finding whose item starts with `item`, or null.
const CertificateFinding* Find(const CertificateRecheck& r, const std::string& item) {
  for (const CertificateFinding& f : r.findings) {
    if (f.item.rfind(item, 0) == 0) return &f;
  }
  return nullptr;
}

TEST(CertificateCheck, AcceptsAnIntactExportAndNamesEachKindOfTampering) {
  // An export of the paper's schedule against the reduced design problem
  // (NOT CERTIFIED: Assumption 3 fails; the re-check confirms what the
  // certificate says, violations included).
  TempDir dir("recheck");
  const std::string problem = dir / "reduced.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  const std::filesystem::path good = std::filesystem::path(dir / "good");
  std::filesystem::create_directories(good);
  const testing::CommandResult e = vic::testing::RunVic(
      "export " + kData + "paper_schedule.yaml --rate 10 --out " + (good / "p").string() +
      " --problem " + problem + " --allow-uncertified");
  ASSERT_TRUE(std::filesystem::exists(good / "p_certificate.json")) << e.out << e.err;
  const ExactOptions exact;
  const CertificateRecheck intact =
      RecheckCertificate((good / "p_certificate.json").string(), exact);
  EXPECT_TRUE(intact.agrees()) << FormatCertificateRecheck("p", intact);
  ASSERT_NE(Find(intact, "C2: verdict"), nullptr);
  EXPECT_NE(Find(intact, "C2: verdict")->detail.find("certified by the exact path"),
            std::string::npos);
  EXPECT_FALSE(intact.not_checked.empty()) << "the validation simulations are not re-run";
  // Assumption 3 is decided again for all t over the tube (the reduced
  // problem has no observer scenario, so no Theorem 1).
  for (const char* item :
       {"A3.lower: verdict", "A3.lower: margins", "A3.upper: verdict", "A3.upper: margins"}) {
    ASSERT_NE(Find(intact, item), nullptr) << item << "\n" << FormatCertificateRecheck("p", intact);
    EXPECT_TRUE(Find(intact, item)->agrees) << item << ": " << Find(intact, item)->detail;
  }
  EXPECT_NE(Find(intact, "A3.lower: verdict")->detail.find("violated for all t over the tube"),
            std::string::npos);

  auto edit_json = [](const std::filesystem::path& f, const auto& change) {
    nlohmann::json j = nlohmann::json::parse(ReadText(f.string()));
    change(j);
    WriteText(f.string(), j.dump(2));
  };
  auto condition = [](nlohmann::json& j, const std::string& id) -> nlohmann::json& {
    for (nlohmann::json& c : j["conditions"]) {
      if (c["id"] == id) return c;
    }
    throw std::runtime_error("no " + id);
  };
  struct Case {
    std::string name, item;
    std::function<void(const std::filesystem::path&)> edit;
  };
  const std::vector<Case> cases = {
      {"csv_edited", "p.csv: SHA-256",
       [](const std::filesystem::path& d) {
         std::string t = ReadText((d / "p.csv").string());
         t[t.rfind(',') + 1] = t[t.rfind(',') + 1] == '4' ? '5' : '4';
         WriteText((d / "p.csv").string(), t);
       }},
      {"header_missing", "p.h: SHA-256",
       [](const std::filesystem::path& d) { std::filesystem::remove(d / "p.h"); }},
      {"verdict_edited", "C3: verdict",
       [&](const std::filesystem::path& d) {
         edit_json(d / "p_certificate.json",
                   [&](nlohmann::json& j) { condition(j, "C3")["verdict"] = "violated"; });
       }},
      {"margin_inflated", "C2: margins",
       [&](const std::filesystem::path& d) {
         edit_json(d / "p_certificate.json",
                   [&](nlohmann::json& j) { condition(j, "C2")["margin_lower_bound"] = 5.0; });
       }},
      {"a3_verdict_edited", "A3.lower: verdict",
       [&](const std::filesystem::path& d) {
         edit_json(d / "p_certificate.json",
                   [&](nlohmann::json& j) { condition(j, "A3.lower")["verdict"] = "certified"; });
       }},
      {"a3_margin_inflated", "A3.upper: margins",
       [&](const std::filesystem::path& d) {
         edit_json(d / "p_certificate.json", [&](nlohmann::json& j) {
           nlohmann::json& c = condition(j, "A3.upper");
           c["worst_margin"] = c["worst_margin"].get<double>() + 0.01;
           c["margin_lower_bound"] = c["worst_margin"];
         });
       }},
      {"eps_raised", "A1.K: verdict",
       [&](const std::filesystem::path& d) {
         edit_json(d / "p_certificate.json", [](nlohmann::json& j) { j["checks"]["eps"] = 3.995; });
       }},
      {"schedule_swapped", "p.csv: holds the schedule",
       [&](const std::filesystem::path& d) {
         // A different schedule, with its SHA-256 put in the certificate.
         std::string t = ReadText((d / "p.yaml").string());
         t.replace(t.find("[4, 4, 4]"), 9, "[5, 5, 5]");
         WriteText((d / "p.yaml").string(), t);
         edit_json(d / "p_certificate.json",
                   [&](nlohmann::json& j) { j["files"]["schedule"]["sha256"] = Sha256Hex(t); });
       }},
  };
  for (const Case& c : cases) {
    const std::filesystem::path d = std::filesystem::path(dir / c.name);
    std::filesystem::copy(good, d, std::filesystem::copy_options::recursive);
    c.edit(d);
    const CertificateRecheck r = RecheckCertificate((d / "p_certificate.json").string(), exact);
    EXPECT_FALSE(r.agrees()) << c.name;
    const CertificateFinding* f = Find(r, c.item);
    ASSERT_NE(f, nullptr) << c.name << "\n" << FormatCertificateRecheck(c.name, r);
    EXPECT_FALSE(f->agrees) << c.name << ": " << f->detail;
    EXPECT_NE(FormatCertificateRecheck(c.name, r).find("DISAGREES  " + c.item), std::string::npos);
  }
  // Not a certificate at all, or no file: bad input naming the file.
  WriteText(dir / "x.json", "{\"format\": \"other\"}");
  EXPECT_THROW(RecheckCertificate(dir / "x.json", exact), InputError);
  EXPECT_THROW(RecheckCertificate(dir / "none.json", exact), InputError);

  // Malformed, or a field of the wrong shape: bad input naming the file and
  // the field (or the line and column) in the reader's words, never the JSON
  // library's ("[json.exception...]").
  const std::string path = (good / "bad.json").string();  // beside the files it names
  const std::string text = ReadText((good / "p_certificate.json").string());
  auto refused = [&](const std::string& bad, const std::vector<std::string>& words,
                     const std::string& what) {
    WriteText(path, bad);
    std::vector<std::string> all = {path};
    all.insert(all.end(), words.begin(), words.end());
    vic::testing::ExpectInputError([&] { RecheckCertificate(path, exact); }, all, what);
    try {
      RecheckCertificate(path, exact);
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
    }
  };
  refused(text.substr(0, text.size() / 2), {"malformed JSON", "line", "not closed"}, "truncated");
  refused("{\n  \"format\": \"vic-certificate\",\n  format_version: 1\n}",
          {"line 3, column 3 (byte 36)", "unexpected 'format_version'", "double quotes"},
          "an unquoted name");
  auto edited = [&](const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json j = nlohmann::json::parse(text);
    change(j);
    return j.dump(2);
  };
  refused(edited([](nlohmann::json& j) { j.erase("schedule"); }), {"schedule: missing field"},
          "no schedule record");
  refused(edited([](nlohmann::json& j) { j["conditions"] = nlohmann::json::object(); }),
          {"conditions: expected an array, found object"}, "conditions not a list");
  refused(edited([&](nlohmann::json& j) { condition(j, "C2").erase("margin_lower_bound"); }),
          {"conditions[].margin_lower_bound: missing field"}, "no proven bound");
  refused(edited([](nlohmann::json& j) { j["checks"]["leg"] = 3; }),
          {"checks.leg: expected a string, found a number"}, "a leg that is a number");
  refused(edited([](nlohmann::json& j) { j["validation"]["within_limits"] = "yes"; }),
          {"validation.within_limits: expected true or false, found string"}, "a string flag");
  refused(edited([](nlohmann::json& j) {
            j["leg_provenance"] = {{"urdf", {{"path", 1}}}};
          }),
          {"leg_provenance.urdf.path: expected a string"}, "a URDF path that is a number");
}

}  // namespace
}  // namespace vic::io

namespace vic::io {
namespace {

// A schedule the reduced design problem certifies (every condition, the
// validation run within its limits).
constexpr const char* kCertifiedSchedule =
    "period_s: 1\nalpha: 5\nH: {constant: [0.2, 0.2, 0.2], sin: [[0.005, 0.005, 0.005]]}\n"
    "D: {constant: [24, 24, 24], cos: [[1, 1, 1]]}\n"
    "K: {constant: [8000, 8000, 8000], sin: [[500, 500, 500]]}\n";

// Exports `schedule` against the reduced problem into DIR/NAME/p*.
std::filesystem::path Export(const TempDir& dir, const std::string& name,
                             const std::string& schedule, bool allow_uncertified) {
  const std::string problem = dir / "reduced.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  const std::filesystem::path out = std::filesystem::path(dir / name);
  std::filesystem::create_directories(out);
  const testing::CommandResult e = vic::testing::RunVic(
      "export " + schedule + " --rate 10 --out " + (out / "p").string() + " --problem " + problem +
      (allow_uncertified ? " --allow-uncertified" : ""));
  EXPECT_TRUE(std::filesystem::exists(out / "p_certificate.json")) << e.out << e.err;
  return out;
}

void EditJson(const std::filesystem::path& f, const std::function<void(nlohmann::json&)>& change) {
  nlohmann::json j = nlohmann::json::parse(ReadText(f.string()));
  change(j);
  WriteText(f.string(), j.dump(2));
}

nlohmann::json& Condition(nlohmann::json& j, const std::string& id) {
  for (nlohmann::json& c : j["conditions"]) {
    if (c["id"] == id) return c;
  }
  throw std::runtime_error("no " + id);
}

// True when `vic verify --certificate` would exit 0; a refusal (InputError)
// is false too.
bool Passes(const std::filesystem::path& certificate, std::string* text) {
  try {
    const CertificateRecheck r = RecheckCertificate(certificate.string(), ExactOptions{});
    *text = FormatCertificateRecheck(certificate.string(), r);
    return r.passes();
  } catch (const InputError& e) {
    *text = e.what();
    return false;
  }
}

TEST(CertificateCheck, ExitZeroOnlyForACertifiedStatusThatEveryVerdictAndConditionBacks) {
  TempDir dir("recheck_pass");
  const std::string schedule = dir / "certified.yaml";
  WriteText(schedule, kCertifiedSchedule);
  const std::filesystem::path good = Export(dir, "good", schedule, false);
  std::string text;
  ASSERT_TRUE(Passes(good / "p_certificate.json", &text)) << text;

  // An honest NOT CERTIFIED export agrees with its files but does not pass.
  const std::filesystem::path honest = Export(dir, "honest", kData + "paper_schedule.yaml", true);
  {
    const CertificateRecheck r =
        RecheckCertificate((honest / "p_certificate.json").string(), ExactOptions{});
    EXPECT_TRUE(r.agrees()) << FormatCertificateRecheck("honest", r);
    EXPECT_FALSE(r.passes());
    EXPECT_NE(FormatCertificateRecheck("honest", r).find("NOT CERTIFIED"), std::string::npos);
  }

  struct Case {
    std::string name;
    std::filesystem::path base;
    std::function<void(const std::filesystem::path&)> edit;
  };
  const std::filesystem::path cert = "p_certificate.json";
  auto edit = [&](const std::function<void(nlohmann::json&)>& change) {
    return [change, cert](const std::filesystem::path& d) { EditJson(d / cert, change); };
  };
  const std::vector<Case> cases = {
      // The NOT CERTIFIED export re-marked certified, its files re-marked to
      // match and re-hashed: the recorded Assumption 3 violation remains.
      {"forged_status", honest,
       [&](const std::filesystem::path& d) {
         const std::string bad = ExportStatusLine(false), ok = ExportStatusLine(true);
         for (const char* f : {"p.yaml", "p.csv", "p.h"}) {
           std::string t = ReadText((d / f).string());
           for (std::size_t at; (at = t.find(bad)) != std::string::npos;)
             t.replace(at, bad.size(), ok);
           WriteText((d / f).string(), t);
         }
         EditJson(d / cert, [&](nlohmann::json& j) {
           j["status"] = "certified";
           j["certified"] = true;
           j["certifier_verdict"] = "certified";
           // The ROS 2 parameter file names the certificate by its hash, so
           // the certificate cannot list it back.
           const std::pair<const char*, const char*> files[] = {
               {"schedule", "p.yaml"}, {"gain_table", "p.csv"}, {"c_header", "p.h"}};
           for (const auto& [key, f] : files)
             j["files"][key]["sha256"] = Sha256Hex(ReadText((d / f).string()));
           j["gain_table"]["sha256"] = j["files"]["gain_table"]["sha256"];
         });
       }},
      {"emptied", good, edit([](nlohmann::json& j) { j["conditions"] = nlohmann::json::array(); })},
      {"deleted", good, edit([](nlohmann::json& j) {
         nlohmann::json kept = nlohmann::json::array();
         for (const nlohmann::json& c : j["conditions"])
           if (c["id"] != "C3") kept.push_back(c);
         j["conditions"] = kept;
       })},
      {"renamed", good, edit([](nlohmann::json& j) { Condition(j, "C3")["id"] = "C9"; })},
      {"overstated", good,
       edit([](nlohmann::json& j) { Condition(j, "C3")["worst_margin"] = 1000.0; })},
      {"version_99", good, edit([](nlohmann::json& j) { j["format_version"] = 99; })},
      {"set_label", good, edit([](nlohmann::json& j) { j["checks"]["condition_set"] = "paper"; })},
      {"absolute_path", good,
       [&](const std::filesystem::path& d) {
         EditJson(d / cert, [&](nlohmann::json& j) {
           j["files"]["c_header"]["file"] = (d / "p.h").string();
         });
       }},
      {"parent_path", good,
       [&](const std::filesystem::path& d) {
         // The certificate one folder down, naming the files above it.
         std::filesystem::create_directories(d / "inner");
         std::filesystem::rename(d / cert, d / "inner" / cert);
         EditJson(d / "inner" / cert, [](nlohmann::json& j) {
           for (const char* key : {"schedule", "gain_table", "c_header"})
             j["files"][key]["file"] = "../" + j["files"][key]["file"].get<std::string>();
         });
       }},
  };
  for (const Case& c : cases) {
    const std::filesystem::path d = std::filesystem::path(dir / c.name);
    std::filesystem::copy(c.base, d, std::filesystem::copy_options::recursive);
    c.edit(d);
    const std::filesystem::path where =
        std::filesystem::exists(d / cert) ? d / cert : d / "inner" / cert;
    EXPECT_FALSE(Passes(where, &text)) << c.name << "\n" << text;
    if (c.name == "forged_status") {
      // Refused for the status itself, not for a re-marking slip.
      EXPECT_NE(text.find("DISAGREES  status"), std::string::npos) << text;
    }
  }
}

}  // namespace
}  // namespace vic::io

namespace vic::io {
namespace {

TEST(CertificateCheck, ADesignCertificateHashesEveryFileOfItsSet) {
  TempDir dir("recheck_design");
  const std::string problem = dir / "reduced.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  const std::filesystem::path out = std::filesystem::path(dir / "d");
  const testing::CommandResult r =
      vic::testing::RunVic("design " + problem + " --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadText((out / "certificate.json").string()));
  std::vector<std::string> listed;
  for (const auto& [key, entry] : j["files"].items()) {
    if (entry["file"].is_string()) listed.push_back(entry["file"].get<std::string>());
  }
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(out)) {
    const std::string name = f.path().filename().string();
    if (name == "certificate.json") continue;
    // The page embeds the certificate and the ROS 2 parameter file names
    // its SHA-256, so the certificate cannot hold theirs.
    if (name == "report.html") continue;
    if (name == "ros2_params.yaml") {
      const std::string sha = Sha256Hex(ReadText((out / "certificate.json").string()));
      EXPECT_NE(ReadText(f.path().string()).find(sha), std::string::npos)
          << "ros2_params.yaml does not name the certificate's SHA-256";
      continue;
    }
    ++files;
    EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end())
        << name << " is not vouched for by the certificate";
  }
  EXPECT_GE(files, 9);  // the exports, the constant schedule, comparison, report, plots
  std::string text;
  EXPECT_TRUE(Passes(out / "certificate.json", &text)) << text;
  for (const char* name : {"report.txt", "comparison.json", "schedule.png"}) {
    const std::filesystem::path d = std::filesystem::path(dir / (std::string("edited_") + name));
    std::filesystem::copy(out, d, std::filesystem::copy_options::recursive);
    WriteText((d / name).string(), ReadText((d / name).string()) + " ");
    EXPECT_FALSE(Passes(d / "certificate.json", &text)) << name;
    EXPECT_NE(text.find(std::string("DISAGREES  ") + name + ": SHA-256"), std::string::npos)
        << text;
  }
}

}  // namespace
}  // namespace vic::io
