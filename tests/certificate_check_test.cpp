// Tests of io/certificate_check.h: an intact export re-checks as agreeing
// in every item; each kind of tampering (an edited or missing file, an
// edited verdict, an inflated margin, a raised eps, a swapped schedule with
// its hash updated) is a finding that names what disagrees; a file that is
// not a certificate is bad input. The export is made by `vic export`.

#include "vic/io/certificate_check.h"

#include <gtest/gtest.h>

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
  EXPECT_FALSE(intact.not_checked.empty()) << "Assumption 3 and Theorem 1 are not re-checked";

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
}

}  // namespace
}  // namespace vic::io
