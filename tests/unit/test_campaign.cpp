// Campaign files and plans (lib/campaign) and the parameter-file editing they use (io/ini_edit).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "campaign/campaign_plan.hpp"
#include "io/ini_edit.hpp"
#include "io/ini_file.hpp"

namespace fs = std::filesystem;
using namespace wingbeat;

namespace {

const std::string kBase = std::string(WINGBEAT_SOURCE_DIR) + "/tests/app/campaign/tiny_bee.ini";

std::string value(const io::IniFile& ini, const std::string& section, const std::string& key) {
  const io::IniEntry* e = ini.find(section, key);
  return e ? e->value : "<absent>";
}

class CampaignFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wingbeat_campaign_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "c.ini";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string campaign(const std::string& extra_campaign_keys = "", const std::string& more = "") {
    return "[Campaign]\nbase=" + kBase + ";\nrealizations=2;\nbeats=2;\nranks_per_run=2;\nstats_beats=2 2;\n" +
           extra_campaign_keys + "[Precursor]\nn=16;\n[State A_I033]\nseries=A;\nintensity=0.33;\nintegral_scale=0.77;\n" +
           "[State B_L032]\nseries=B;\nintensity=0.33;\nintegral_scale=0.32;\n" + more;
  }
  std::string error_of(const std::string& text) {
    try {
      campaign::read_campaign(write(text));
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "<no error>";
  }
  fs::path dir_;
};

}  // namespace

TEST(IniEdit, ReplacesInPlaceAddsWhatIsMissing) {
  const std::string text =
      "; head\n[Time]\nTmax=1.0; the end\nCFL=0.2;\nTmax=3.0;\n[Saving]\ntsave=0.1;\n\n[Insects]\nx0=1 2 3;\n";
  const std::string out = io::ini_with_overrides(
      text, {{"Time", "Tmax", "6"}, {"Saving", "it_checkpoint", "40"}, {"FFT", "planner", "estimate"}, {"Time", "CFL", "0.4"}},
      "t.ini");
  const io::IniFile ini = io::IniFile::parse(out, "out");
  EXPECT_EQ(value(ini, "Time", "Tmax"), "6");
  EXPECT_EQ(value(ini, "Time", "CFL"), "0.4");
  EXPECT_EQ(value(ini, "Saving", "it_checkpoint"), "40");
  EXPECT_EQ(value(ini, "Saving", "tsave"), "0.1");
  EXPECT_EQ(value(ini, "FFT", "planner"), "estimate");
  EXPECT_EQ(value(ini, "Insects", "x0"), "1 2 3");
  int tmax = 0;
  for (const auto& e : ini.entries()) tmax += e.key == "Tmax";
  EXPECT_EQ(tmax, 1) << out;  // the repeat is dropped: the run sees the key once
  EXPECT_NE(out.find("Tmax=6; the end\n"), std::string::npos) << out;  // its comment kept
  EXPECT_LT(out.find("it_checkpoint=40;"), out.find("[Insects]")) << out;  // at the end of its own section
  EXPECT_NE(out.find("; head\n"), std::string::npos);
  EXPECT_THROW(io::ini_with_overrides("[A\nx=1;\n", {}, "bad.ini"), io::InputError);
}

TEST_F(CampaignFile, PlansPrecursorsRunsAndTheirParameters) {
  const campaign::CampaignConfig c = campaign::read_campaign(write(campaign("checkpoint_every=40;\n")));
  ASSERT_EQ(c.states.size(), 2u);
  EXPECT_EQ(c.base.n[1], 32);
  EXPECT_EQ(c.inlet_thickness, 2);  // 0.25 R at dx = R/8
  const campaign::CampaignPlan plan = campaign::plan_campaign(c);
  ASSERT_EQ(plan.tasks.size(), 7u);
  EXPECT_EQ(plan.tasks[0].id, "A_I033/precursor");
  EXPECT_EQ(plan.tasks[1].id, "B_L032/precursor");
  EXPECT_EQ(plan.tasks[2].id, "laminar");
  EXPECT_EQ(plan.tasks[3].id, "A_I033/r01");
  EXPECT_EQ(plan.tasks[3].depends_on, "A_I033/precursor");
  EXPECT_EQ(plan.tasks[4].field_index, 1);
  EXPECT_EQ(plan.tasks[4].precursor_n, 16);
  EXPECT_EQ(plan.tasks[4].field_n, 32);

  const io::IniFile run = io::IniFile::parse(plan.tasks[3].parameters, "run");
  EXPECT_EQ(value(run, "TurbulentInlet", "use_turbulent_inlet"), "yes");
  EXPECT_NEAR(std::stod(value(run, "TurbulentInlet", "rescale")), 0.33 * 1.246, 1e-9);  // I u_inf
  EXPECT_EQ(value(run, "TurbulentInlet", "file_ux"), "ux_turb.h5");
  EXPECT_EQ(value(run, "TurbulentInlet", "inlet_thickness"), "2");
  EXPECT_EQ(value(run, "Time", "Tmax"), "2");
  EXPECT_EQ(value(run, "Saving", "it_checkpoint"), "40");
  const std::string motion = value(run, "Insects", "FlappingMotion_left");
  ASSERT_EQ(motion.rfind("from_file::/", 0), 0u) << motion;  // absolute: the run starts in its own folder
  EXPECT_TRUE(fs::exists(motion.substr(11))) << motion;
  const io::IniFile laminar = io::IniFile::parse(plan.tasks[2].parameters, "laminar");
  EXPECT_EQ(value(laminar, "TurbulentInlet", "use_turbulent_inlet"), "no");

  const io::IniFile pre_a = io::IniFile::parse(plan.tasks[0].parameters, "a");
  const io::IniFile pre_b = io::IniFile::parse(plan.tasks[1].parameters, "b");
  EXPECT_NE(value(pre_a, "InitialCondition", "seed"), value(pre_b, "InitialCondition", "seed"));
  // N_R fields after a spin-up of one save interval: Tmax = N_R tsave.
  EXPECT_NEAR(std::stod(value(pre_a, "Time", "Tmax")), 2.0 * std::stod(value(pre_a, "Saving", "tsave")), 1e-9);
  EXPECT_EQ(value(pre_a, "Resolution", "nx"), "16");

  // Cost: steps = beats max|u| / (CFL dx), max|u| = 7.2 + 3 I u_inf; core-h = steps points cost / 3600.
  const double steps = std::ceil(2.0 * (7.2 + 3.0 * 0.33 * 1.246) / (0.4 * 0.125));
  EXPECT_EQ(plan.tasks[3].steps, steps);
  EXPECT_NEAR(plan.tasks[3].core_hours, steps * 48 * 32 * 32 * 8.7e-8 / 3600.0, 1e-15);
  double sum = 0;
  for (const auto& t : plan.tasks) sum += t.core_hours;
  EXPECT_NEAR(plan.core_hours, sum, 1e-15);
}

TEST_F(CampaignFile, AResolutionMovesTheBaseByTheCaseRules) {
  // tiny_bee.ini is R/8 (48 x 32 x 32, C_eta 3.614e-2, sponge 6 points); at R/16 `wingbeat case`'s
  // rules give the demo's grid: 96 x 64 x 64, C_eta = 2.5e-4 (1152/96)^2 = 0.036, 12 sponge points.
  const campaign::CampaignConfig c = campaign::read_campaign(write(campaign("resolution=16;\n")));
  EXPECT_EQ(c.base.n[0], 96);
  EXPECT_EQ(c.base.n[2], 64);
  EXPECT_EQ(c.inlet_thickness, 4);  // 0.25 R at dx = R/16
  const campaign::CampaignPlan plan = campaign::plan_campaign(c);
  for (int k : {2, 3}) {  // the laminar run and a realization
    const io::IniFile run = io::IniFile::parse(plan.tasks[static_cast<std::size_t>(k)].parameters, "run");
    EXPECT_EQ(value(run, "Resolution", "nx"), "96");
    EXPECT_EQ(value(run, "Resolution", "nz"), "64");
    EXPECT_NEAR(std::stod(value(run, "Penalization", "eps")), 2.5e-4 * 12.0 * 12.0, 1e-12);
    EXPECT_EQ(value(run, "Sponge", "sponge_thickness"), "12");
  }
  EXPECT_NE(error_of(campaign("resolution=16;\ngrid=96 64 64;\n")).find("grid and resolution: give one"), std::string::npos);
}

TEST_F(CampaignFile, AStateMayHaveAPrecursorFinerThanTheTunnel) {
  // B_L032 (the last section, which `more` extends) at 64^3, as a strong state's k_max eta needs,
  // in a tunnel of ny = 32: its fields are truncated spectrally to 32^3.
  const campaign::CampaignConfig c = campaign::read_campaign(write(campaign("", "precursor_n=64;\n")));
  const campaign::CampaignPlan plan = campaign::plan_campaign(c);
  ASSERT_EQ(plan.tasks.size(), 7u);
  EXPECT_EQ(plan.tasks[0].n[0], 16);  // A_I033: [Precursor] n
  EXPECT_EQ(plan.tasks[1].id, "B_L032/precursor");
  EXPECT_EQ(plan.tasks[1].n[0], 64);
  const campaign::Task& r = plan.tasks[5];
  EXPECT_EQ(r.id, "B_L032/r01");
  EXPECT_EQ(r.precursor_n, 64);
  EXPECT_EQ(r.field_n, 32);
  EXPECT_NE(error_of(campaign("", "precursor_n=8;\n")).find("precursor_n = '8'"), std::string::npos)
      << error_of(campaign("", "precursor_n=8;\n"));
}

TEST_F(CampaignFile, BadFilesNameTheKeyAndWhatIsAllowed) {
  EXPECT_NE(error_of(campaign("", "[State X]\nserie=A;\nintensity=0.1;\nintegral_scale=0.5;\n")).find("[State X] serie = 'A': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("realizations=0;\n")).find("realizations = '0': allowed: an integer in [1, 99]"), std::string::npos);
  EXPECT_NE(error_of(campaign("ranks_per_run=33;\n")).find("the launcher cannot split the grid 48 x 32 x 32"), std::string::npos);
  EXPECT_NE(error_of(campaign("", "[State C]\nintensity=0.3;\nintegral_scale=0.5;\nfields=nowhere;\n")).find("a missing HIT field"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("flight=free;\n")).find("flight = free but the base run"), std::string::npos);
  EXPECT_NE(error_of(campaign("stats_beats=2 3;\n")).find("stats_beats = 2 3"), std::string::npos);
  EXPECT_NE(error_of(campaign("", "[State D]\nseries=C;\nintensity=0.3;\nintegral_scale=0.5;\n")).find("allowed: A | B | -"),
            std::string::npos);
  EXPECT_NE(error_of(campaign("", "[State laminar]\nintensity=0.3;\nintegral_scale=0.5;\n")).find("a state's name is its folder"),
            std::string::npos);
  EXPECT_NE(error_of("[Campaign]\nbase=missing.ini;\n").find("does not exist"), std::string::npos);
  // Every error at once, not only the first.
  const std::string both = error_of(campaign("beats=-1;\n", "[Sweep]\nx=1;\n"));
  EXPECT_NE(both.find("[Campaign] beats = '-1'"), std::string::npos) << both;
  EXPECT_NE(both.find("unknown section [Sweep]"), std::string::npos) << both;
}
