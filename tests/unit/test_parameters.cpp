#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io/ini_file.hpp"
#include "io/parameters.hpp"
#include "io/run_config.hpp"
#include "io/run_estimate.hpp"
#include "io/schema.hpp"
#include "shared_data.hpp"

using namespace wingbeat::io;

namespace {

const char* kMinimal =
    "; a comment line\n"
    "[Resolution]\nnx=32;\nny=16; trailing comment\nnz = 8 ;\n"
    "[Time]\nTmax=1.5d0;\nCFL=;  empty value: the default\n"
    "[ReynoldsNumber]\nnu=1.0D-3;\n"
    "[Dealiasing]\niDealias=no;\n";

Parameters parse(const std::string& text, bool strict = false) {
  return Parameters::from_ini(IniFile::parse(text, "test.ini"), strict);
}

std::string error_of(const std::string& text, bool strict = false) {
  try {
    parse(text, strict);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IniFile, ReadsFlusiDialect) {
  const IniFile f = IniFile::parse(kMinimal, "test.ini");
  ASSERT_NE(f.find("Resolution", "ny"), nullptr);
  EXPECT_EQ(f.find("Resolution", "ny")->value, "16");
  EXPECT_EQ(f.find("Resolution", "nz")->value, "8");
  EXPECT_EQ(f.find("Resolution", "nz")->line, 5);
  EXPECT_EQ(f.find("Time", "CFL")->value, "");
  EXPECT_TRUE(f.has_section("Dealiasing"));
  EXPECT_THROW(IniFile::parse("nx=3;\n", "x.ini"), InputError);          // key before a section
  EXPECT_THROW(IniFile::parse("[Resolution\nnx=3;\n", "x.ini"), InputError);
  EXPECT_THROW(IniFile::parse("[A]\njust words\n", "x.ini"), InputError);
}

TEST(Parameters, TypesDefaultsFortranRealsAndBooleans) {
  const Parameters p = parse(kMinimal);
  EXPECT_EQ(p.integer("Resolution", "nx"), 32);
  EXPECT_DOUBLE_EQ(p.real("Time", "Tmax"), 1.5);
  EXPECT_DOUBLE_EQ(p.real("ReynoldsNumber", "nu"), 1e-3);
  EXPECT_DOUBLE_EQ(p.real("Time", "CFL"), 0.1);  // empty value took the default
  EXPECT_FALSE(p.boolean("Dealiasing", "iDealias"));
  EXPECT_DOUBLE_EQ(p.real("Geometry", "xl"), 6.283185307179586);
  EXPECT_EQ(p.text("InitialCondition", "inicond"), "quiescent");
  EXPECT_NE(p.effective_ini().find("nu=1.0D-3;"), std::string::npos);
}

TEST(Parameters, VectorsAndLengthsInGridSpacings) {
  KeySpec vec;
  vec.kind = Kind::vector3;
  const auto v = std::get<std::array<double, 3>>(parse_value(vec, "0.05 -0.3165 0.0"));
  EXPECT_DOUBLE_EQ(v[1], -0.3165);
  EXPECT_THROW(parse_value(vec, "1 2"), InputError);
  KeySpec len;
  len.kind = Kind::length;
  const auto l = std::get<Length>(parse_value(len, "4.0*dx"));
  EXPECT_TRUE(l.in_dx);
  EXPECT_DOUBLE_EQ(l.resolve(0.25), 1.0);
  EXPECT_DOUBLE_EQ(std::get<Length>(parse_value(len, "0.02")).resolve(0.25), 0.02);
}

TEST(Parameters, ErrorsNameFileLineSectionKeyValueAndRange) {
  const std::string e = error_of(std::string(kMinimal) + "[ReynoldsNumber]\nnu=-1;\n");
  EXPECT_NE(e.find("test.ini:14: [ReynoldsNumber] nu = '-1'"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: >= 0"), std::string::npos) << e;
  EXPECT_NE(error_of("[Resolution]\nnx=32;\nny=32;\n[Time]\nTmax=1;\n").find("[Resolution] nz is required"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "[Time]\nCFL=nan;\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "[Time]\niTimeMethodFluid=FSI_AB2_iteration;\n").find("not supported yet"),
            std::string::npos);
}

TEST(Parameters, UnknownKeysWarnOrFailWhenStrict) {
  const std::string text = std::string(kMinimal) + "[Time]\ncfl=0.2;\n";
  const Parameters p = parse(text);
  ASSERT_EQ(p.warnings().size(), 1u);
  EXPECT_NE(p.warnings()[0].find("did you mean 'CFL'"), std::string::npos);
  EXPECT_NE(error_of(text, true).find("unknown key"), std::string::npos);
}

TEST(Parameters, FlusiKeysNotSupportedYetAreListedOrRefused) {
  const Parameters p = parse(std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=Insect;\n" +
                             "[Insects]\nb_body=0.2;\n[Saving]\nsave_only_one_period=no;\n");
  EXPECT_EQ(p.not_supported_yet().size(), 2u);
  const std::string e = error_of(std::string(kMinimal) + "[Saving]\nsave_only_one_period=yes;\n");
  EXPECT_NE(e.find("not supported yet by Wingbeat"), std::string::npos) << e;
}

TEST(Parameters, SectionsOfSwitchedOffFeaturesAreNotReadAsInFlusi) {
  // FLUSI's sphere files carry an [Insects] section FLUSI never reads (iMask is not Insect).
  const std::string insects = "[Insects]\nBodyType=ellipsoid;\nBodyMotion=fixed;\nWingShape=TwoEllipses;\n";
  const Parameters sphere = parse(std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=sphere;\n" + insects);
  ASSERT_EQ(sphere.not_read().size(), 1u);
  EXPECT_EQ(sphere.not_read()[0], "[Insects]: 3 key(s) not used, as in FLUSI (iMask=sphere is not Insect)");
  EXPECT_EQ(sphere.text("Insects", "BodyType"), "bumblebee");  // the default, unused
  EXPECT_EQ(error_of(std::string(kMinimal) + insects), "");  // without iPenalization not read either
  const std::string on = error_of(std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=Insect;\n" + insects);
  EXPECT_NE(on.find("BodyType = 'ellipsoid'"), std::string::npos) << on;  // read, and refused
  // The passive scalar's keys count only with use_passive_scalar=1, and FLUSI reads the sections
  // of its n_scalars scalars only.
  const std::string scalar = "[PassiveScalar]\nn_scalars=1;\n[Scalar1]\nkappa=-1;\n[Scalar2]\ninicond=bad;\n";
  const Parameters off = parse(std::string(kMinimal) + scalar);
  EXPECT_EQ(off.not_read().size(), 3u);
  const std::string scalar_on = "[PassiveScalar]\nuse_passive_scalar=1;\nn_scalars=1;\n";
  const std::string bad = error_of(std::string(kMinimal) + scalar_on + "[Scalar1]\nkappa=-1;\n[Scalar2]\ninicond=bad;\n");
  EXPECT_NE(bad.find("[Scalar1] kappa = '-1'"), std::string::npos) << bad;
  EXPECT_EQ(bad.find("Scalar2"), std::string::npos) << bad;  // n_scalars=1: not read
}

TEST(Parameters, PassiveScalarsAsFlusiReadsThem) {
  const std::string on = "[PassiveScalar]\nuse_passive_scalar=1;\nn_scalars=2;\nkappa=0.01;\n[Penalization]\n"
                         "iPenalization=1;\niMask=sphere;\neps=1e-3;\n[Geometry]\nSize=0.5;\n[Scalar2]\nkappa=0.02;\ninicond=cosine;\n";
  const Parameters p = parse(std::string(kMinimal) + on);
  const RunConfig c = RunConfig::from(p);
  ASSERT_TRUE(c.scalars.has_value());
  ASSERT_EQ(c.scalars->scalars.size(), 2u);
  // [Scalar1] is absent: FLUSI's defaults (kappa 0.1, eps the fluid's, right_left_discontinuous);
  // [PassiveScalar] kappa is not FLUSI's key (a warning says where FLUSI reads it).
  EXPECT_EQ(c.scalars->scalars[0].kappa, 0.1);
  EXPECT_EQ(c.scalars->scalars[0].eps, 1e-3);
  EXPECT_EQ(c.scalars->scalars[0].inicond, wingbeat::scalar::Inicond::right_left_discontinuous);
  EXPECT_EQ(c.scalars->scalars[1].kappa, 0.02);
  EXPECT_EQ(c.scalars->scalars[1].inicond, wingbeat::scalar::Inicond::cosine);
  EXPECT_EQ(c.scalars->gradient, wingbeat::scalar::DiffusivityGradient::exact);
  bool warned = false;
  for (const auto& w : p.warnings()) warned = warned || w.find("kappa = '0.01': unknown key (FLUSI does not read it") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_NE(p.effective_ini().find("[Scalar2]\nkappa=0.02;"), std::string::npos);
  // FLUSI's RK2 and RK4 abort with scalars; no scalar to compute is refused too.
  const auto refusal = [&](const std::string& extra) {
    try {
      RunConfig::from(parse(std::string(kMinimal) + on + extra));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("[Time]\niTimeMethodFluid=RK4;\n").find("iTimeMethodFluid = 'RK4': use_passive_scalar=1 needs FLUSI's AB2"),
            std::string::npos);
  EXPECT_NE(refusal("[PassiveScalar]\nn_scalars=0;\n").find("n_scalars = '0'"), std::string::npos);
  EXPECT_NE(refusal("[Scalar1]\nsourceterm=gauss_blob;\nsourceterm_x0=1 1 1;\n").find("sourceterm_x0"), std::string::npos);
}

TEST(Parameters, FlusisOlderMeanFlowSwitchAndDefaults) {
  // params.f90: iMeanFlow=1 sets the three modes to fixed; ux, uy, uz default to 1.
  const RunConfig c = RunConfig::from(parse(std::string(kMinimal) + "[MeanFlow]\niMeanFlow=1;\niMeanFlow_y=free;\nux=0.5;\n"));
  EXPECT_EQ(c.physics.mean_flow_modes, (std::array<std::string, 3>{"fixed", "fixed", "fixed"}));
  EXPECT_EQ(c.mean_flow, (std::array<double, 3>{0.5, 1.0, 1.0}));
  const RunConfig zero = RunConfig::from(parse(std::string(kMinimal) + "[MeanFlow]\niMeanFlow=0;\n"));
  EXPECT_EQ(zero.physics.mean_flow_modes, (std::array<std::string, 3>{"free", "free", "free"}));
  // FLUSI's restart: backup::FILE continues from FILE, a bare backup from the newer of the two.
  const RunConfig backup = RunConfig::from(parse(std::string(kMinimal) + "[InitialCondition]\ninicond=backup::run/b0.h5;\n"));
  EXPECT_EQ(backup.backup, "run/b0.h5");
  EXPECT_EQ(RunConfig::from(parse(std::string(kMinimal) + "[InitialCondition]\ninicond=backup;\n")).backup, "auto");
  EXPECT_NE(error_of(std::string(kMinimal) + "[InitialCondition]\ninicond=backup::;\n").find("not one of the allowed"),
            std::string::npos);  // no file named
}

TEST(Parameters, FlusisDefaultsOfTheObstacle) {
  // params.f90: x0, y0, z0 default to the box centre; Size to 0, which draws nothing, so a sphere
  // or a ring must name it.
  const std::string sphere = "[Resolution]\nnx=16;\nny=16;\nnz=16;\n[Time]\nTmax=1;\n[Geometry]\nxl=2;\nyl=4;\nzl=6;\n"
                             "[Penalization]\niPenalization=1;\niMask=sphere;\n";
  const RunConfig c = RunConfig::from(parse(sphere + "[Geometry]\nSize=0.5;\ny0=0.25;\n"));
  EXPECT_EQ(c.physics.centre, (std::array<double, 3>{1.0, 0.25, 3.0}));
  EXPECT_EQ(c.physics.size, 0.5);
  try {
    RunConfig::from(parse(sphere));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[Geometry] Size is required with iMask=sphere"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RunConfig::from(parse(std::string(kMinimal) + "[InitialCondition]\ninicond=VortexRing;\nomega1=1;\n")), InputError);
  EXPECT_NO_THROW(RunConfig::from(parse(std::string(kMinimal) + "[Penalization]\niMask=sphere;\n")));  // penalization off
  // The other defaults taken from FLUSI: no practical step limit, a year of wall time, a heavy fluid.
  const Parameters p = parse(kMinimal);
  EXPECT_EQ(p.integer("Time", "nt"), 9999999);
  EXPECT_EQ(p.real("Saving", "wtimemax"), 8760.0);
  EXPECT_EQ(p.real("MeanFlow", "m_fluid"), 999e9);
}

TEST(Parameters, RunConfigChecksKeysTogether) {
  const Parameters odd = parse("[Resolution]\nnx=31;\nny=16;\nnz=8;\n[Time]\nTmax=1;\n");
  try {
    RunConfig::from(odd);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nx = '31': must be even"), std::string::npos) << e.what();
  }
  const Parameters infile = parse(std::string(kMinimal) + "[InitialCondition]\ninicond=infile;\n");
  EXPECT_THROW(RunConfig::from(infile), InputError);
}

TEST(Parameters, FurtherInsectSectionsTakeTheFirstInsectsKeysTheyDoNotGive) {
  const std::string insects = std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=Insect;\n" +
                              "[Insects]\nx0=1 2 3;\nyawpitchroll_0=180 -24.5 0;\nLeftWing=no;\nRightWing=no;\n"
                              "[Insects2]\nx0=4 5 6;\n[Insects3]\nyawpitchroll_0=90 0 0;\nBodyType=coin;\n";
  const Parameters p = parse(insects);
  ASSERT_EQ(p.insect_sections(), 3);
  EXPECT_EQ(Parameters::insect_section(2), "Insects3");
  EXPECT_EQ(p.vector3("Insects2", "x0")[2], 6.0);
  EXPECT_EQ(p.vector3("Insects2", "yawpitchroll_0")[0], 180.0);  // from [Insects]
  EXPECT_EQ(p.vector3("Insects3", "x0")[0], 1.0);
  EXPECT_EQ(p.text("Insects3", "BodyType"), "coin");
  EXPECT_EQ(p.text("Insects2", "BodyType"), "bumblebee");  // [Insects]' default
  EXPECT_FALSE(p.boolean("Insects3", "LeftWing"));
  EXPECT_NE(p.where("Insects2", "x0").find("test.ini:"), std::string::npos);
  // params_used.ini writes every insect's section and reads back the same.
  const Parameters again = Parameters::from_ini(IniFile::parse(p.effective_ini(), "again.ini"));
  ASSERT_EQ(again.insect_sections(), 3);
  EXPECT_EQ(again.vector3("Insects3", "yawpitchroll_0")[0], 90.0);
  EXPECT_EQ(parse(kMinimal).insect_sections(), 1);

  std::string e = error_of(std::string(kMinimal) + "[Insects]\nx0=1 2 3;\n[Insects3]\nx0=1 1 1;\n");
  EXPECT_NE(e.find("[Insects3] without [Insects2]"), std::string::npos) << e;
  e = error_of(std::string(kMinimal) + "[Insects]\n[Insects1]\nx0=1 1 1;\n");
  EXPECT_NE(e.find("section [Insects1]"), std::string::npos) << e;
  e = error_of(std::string(kMinimal) + "[Insects]\n[Insects2]\nmass=-1;\n");
  EXPECT_NE(e.find("test.ini:15: [Insects2] mass = '-1': '-1' is out of range"), std::string::npos) << e;
  // FLUSI's insect keys Wingbeat does not read yet are listed with the section they came from.
  const Parameters other = parse(std::string(kMinimal) + "[Insects]\n[Insects2]\nwing_fsi=no;\n");
  ASSERT_EQ(other.not_supported_yet().size(), 1u);
  EXPECT_NE(other.not_supported_yet()[0].find("[Insects2] wing_fsi"), std::string::npos);
  // A second insect needs iMask=Insect, and a free one the coupled stepper.
  try {
    RunConfig::from(parse(std::string(kMinimal) + "[Insects]\n[Insects2]\nx0=1 1 1;\n"));
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("needs [Penalization] iMask=Insect"), std::string::npos) << err.what();
  }
}

TEST(Schema, EverySupportedKeyHasADocAndAValidDefault) {
  for (const auto& s : schema()) {
    EXPECT_FALSE(s.doc.empty()) << s.section << "/" << s.key;
    if (s.supported && !s.required && !s.default_value.empty()) {
      EXPECT_NO_THROW(parse_value(s, s.default_value)) << s.section << "/" << s.key;
    }
  }
  EXPECT_NE(schema_markdown().find("| Time | `CFL` |"), std::string::npos);
}

// Every key FLUSI's parameter reading knows (the list read off FLUSI's source, tests/data) has its
// own entry in the schema: supported, ignored or not supported yet. So an entry dropped from the
// schema, or a section wildcard standing in for keys, fails here.
TEST(Schema, KnowsEveryKeyFlusiReads) {
  const std::string path = std::string(WINGBEAT_SOURCE_DIR) + "/tests/data/flusi_keys.txt";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  int keys = 0, supported = 0, ignored = 0, not_yet = 0;
  std::string unknown;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string section, key, extra;
    if (!(words >> section)) continue;
    ASSERT_TRUE(words >> key) << path << ": '" << line << "' is not 'SECTION KEY'";
    ASSERT_FALSE(words >> extra) << path << ": '" << line << "' is not 'SECTION KEY'";
    ++keys;
    const KeySpec* s = find_spec(section, key);
    if (s == nullptr || s->key != key) unknown += " [" + section + "] " + key;
    else if (s->supported) ++supported;
    else if (s->ignored) ++ignored;
    else ++not_yet;
  }
  EXPECT_GE(keys, 200) << path << " holds too few keys: not the list read off FLUSI";
  EXPECT_EQ(unknown, "") << "FLUSI keys the schema does not know:" << unknown;
  std::printf("FLUSI keys: %d, supported %d, ignored %d, not supported yet %d\n", keys, supported, ignored, not_yet);
}

TEST(Schema, EachKeyHasOneEntryAndNoSectionWildcard) {
  std::set<std::string> seen;
  for (const auto& s : schema()) {
    EXPECT_NE(s.key, "*") << "[" << s.section << "]: a wildcard; give the section's keys one by one";
    EXPECT_TRUE(seen.insert(s.section + "/" + s.key).second) << s.section << "/" << s.key << " is listed twice";
    EXPECT_FALSE(s.ignored && s.supported) << s.section << "/" << s.key;
  }
}

TEST(Parameters, FlusiKeysThatChangeNothingAreListedAsIgnored) {
  const Parameters p = parse(std::string(kMinimal) + "[Time]\ntstart=5;\n[MHD]\neta=0.1;\n[Saving]\nbackup_type=two-files;\n");
  ASSERT_EQ(p.ignored().size(), 3u);
  EXPECT_NE(p.ignored()[0].find("[Time] tstart = 5 (line 14): FLUSI overwrites it"), std::string::npos) << p.ignored()[0];
  EXPECT_TRUE(p.warnings().empty());
  EXPECT_TRUE(p.not_supported_yet().empty());
  EXPECT_EQ(error_of(std::string(kMinimal) + "[Time]\ntstart=5;\n", true), "");  // strict: known keys
  // Keys FLUSI does not know either stay unknown, in [Insects] too (no wildcard any more).
  const Parameters odd = parse(std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=Insect;\niMoving=1;\n"
                                                       "[Insects]\nWingFSI=yes;\n");
  ASSERT_EQ(odd.warnings().size(), 1u);
  EXPECT_NE(odd.warnings()[0].find("[Insects] WingFSI = 'yes': unknown key"), std::string::npos) << odd.warnings()[0];
}

TEST(Parameters, FlusiFeaturesWingbeatLacksAreRefusedOnlyWhenAskedFor) {
  // FLUSI's default values, and parameters of those features, request nothing.
  const Parameters p = parse(std::string(kMinimal) + "[FSI-equation]\nequation=navier-stokes;\n"
                                                     "[artificial-compressibility]\nc_0=20;\n"
                                                     "[SaveSlices]\nuse_slicing=no;\nslice1=4;\n"
                                                     "[SolidModel]\nuse_solid_model=no;\nns=32;\n[Averaging]\ntime_avg=no;\n");
  EXPECT_EQ(p.not_supported_yet().size(), 7u);
  EXPECT_TRUE(p.warnings().empty());
  for (const char* ask : {"[FSI-equation]\nequation=artificial-compressibility;\n", "[SaveSlices]\nuse_slicing=yes;\n",
                          "[SaveSlices]\nsave_slices=yes;\n", "[SolidModel]\nuse_solid_model=yes;\n",
                          "[Averaging]\ntime_avg=yes;\n", "[Saving]\niSaveSpectrae=yes;\n",
                          "[Flexible_wing]\nuse_flexible_wing_model=yes;\n"}) {
    const std::string e = error_of(std::string(kMinimal) + ask);
    EXPECT_NE(e.find("not supported yet by Wingbeat"), std::string::npos) << ask << ": " << e;
  }
  // Values of supported choices that only FLUSI has are "not supported yet", not "not allowed".
  const std::string mask = error_of(std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=from_file::m.h5;\n");
  EXPECT_NE(mask.find("'from_file::m.h5' is not supported yet"), std::string::npos) << mask;
}

// FLUSI's own files must read unchanged (ECOSYSTEM.md §1). They live in ../shared, read in place.
TEST(FlusiFiles, EveryIniUnderSharedBumblebeeParses) {
  const std::filesystem::path root = wingbeat::test::shared_dir() / "data" / "bumblebee";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no " << root << ": shared data absent, test skipped";
  int files = 0, parameter_files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".ini") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    const IniFile ini = IniFile::read(entry.path().string());  // the dialect: must not throw
    if (!ini.has_section("Resolution")) continue;             // kinematics / geometry tables
    ++parameter_files;
    // A parameter file either loads, or fails only because it asks for physics not there yet.
    try {
      Parameters::from_ini(ini);
    } catch (const InputError& e) {
      std::string text = e.what(), line;
      std::istringstream lines(text);
      while (std::getline(lines, line)) EXPECT_NE(line.find("not supported yet"), std::string::npos) << line;
    }
  }
  EXPECT_GE(files, 8);
  EXPECT_GE(parameter_files, 5);
}

TEST(Parameters, AMisspeltSectionOrKeyNamesTheNearestOne) {
  const Parameters p = parse(std::string(kMinimal) + "[Tme]\nCFL=0.2;\n[Time]\nCLF=0.2;\n");
  ASSERT_EQ(p.warnings().size(), 2u);
  EXPECT_NE(p.warnings()[0].find("unknown section (did you mean [Time]?)"), std::string::npos) << p.warnings()[0];
  EXPECT_NE(p.warnings()[1].find("unknown key (did you mean 'CFL'?)"), std::string::npos) << p.warnings()[1];
}

TEST(Parameters, AnErrorCarriesTheWarningsThatMayExplainIt) {
  // [Insect] for [Insects]: its keys are unknown, and the insect then lacks its kinematics.
  const std::string text = std::string(kMinimal) +
                           "[Penalization]\niPenalization=1;\niMask=Insect;\n"
                           "[Insect]\nFlappingMotion_left=from_file::kinematics.ini;\n";
  try {
    RunConfig::from(parse(text));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("warnings, which may explain it:"), std::string::npos) << m;
    EXPECT_NE(m.find("[Insect] FlappingMotion_left = 'from_file::kinematics.ini': unknown section (did you mean "
                     "[Insects]?)"),
              std::string::npos)
        << m;
  }
}

TEST(RunEstimate, MemoryOfTheLargestSlabAndTheStepOfTheRules) {
  // 32 x 16 x 8 in a 2 pi box: 3 ranks get slabs of 3, 3, 2 z planes (FFTW-MPI's blocks).
  const RunConfig c = RunConfig::from(parse(std::string(kMinimal) + "[MeanFlow]\nux=2.0;\n[Time]\nCFL=0.2;\n"));
  const RunEstimate one = estimate_run(c, 1), three = estimate_run(c, 3);
  EXPECT_EQ(one.points, 32L * 16 * 8);
  EXPECT_EQ(one.largest_slab_planes, 8);
  EXPECT_EQ(three.largest_slab_planes, 3);
  EXPECT_DOUBLE_EQ(one.bytes_per_rank, kBytesPerSlabPointOneRank * 8 * 16 * 32 + kBaseBytesPerRank);
  EXPECT_DOUBLE_EQ(three.bytes_per_rank, kBytesPerSlabPointRanks * 3 * 16 * 32 + kBaseBytesPerRank);
  // No insect: the CFL rule at the mean flow's |u| = 2, dx = 2 pi / 32; Tmax = 1.5.
  const double dt = 0.2 * (2 * 3.141592653589793 / 32) / 2.0;
  EXPECT_EQ(one.dt_bound, "CFL");
  EXPECT_NEAR(one.dt, dt, 1e-15);
  EXPECT_EQ(one.steps, std::ceil(1.5 / dt));
  // dt_max below it binds; a fixed step is the step.
  const RunConfig capped = RunConfig::from(parse(std::string(kMinimal) + "[MeanFlow]\nux=2.0;\n[Time]\ndt_max=1e-3;\n"));
  EXPECT_EQ(estimate_run(capped, 1).dt_bound, "dt_max");
  EXPECT_DOUBLE_EQ(estimate_run(capped, 1).dt, 1e-3);
  const RunConfig fixed = RunConfig::from(parse(std::string(kMinimal) + "[Time]\ndt_fixed=0.01;\nnt=7;\n"));
  EXPECT_EQ(estimate_run(fixed, 1).dt_bound, "dt_fixed");
  EXPECT_EQ(estimate_run(fixed, 1).steps, 7.0);  // nt stops it before Tmax
}

TEST(RunEstimate, ABeeTooCoarseToMeanAnythingIsSaidSo) {
  const std::string base = std::string(WINGBEAT_SOURCE_DIR) + "/tests/app/campaign/tiny_bee.ini";  // 48 x 32 x 32
  const RunConfig c = RunConfig::from(Parameters::load(base));
  const std::vector<std::string> w = resolution_warnings(c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("insect 1: its wing is 0.5 R thick"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("dx = R/8 is coarser than"), std::string::npos) << w[1];
  const RunEstimate e = estimate_run(c, 2);
  EXPECT_EQ(e.u_max, kBeeMaxVelocity);  // a bee's measured max|u|, not its mean flow
  const RunConfig demo = RunConfig::from(Parameters::load(std::string(WINGBEAT_SOURCE_DIR) + "/app/cases/bumblebee_tethered_demo.ini"));
  EXPECT_TRUE(resolution_warnings(demo).empty());  // R/16, 0.25 R: the coarsest the project uses
}

TEST(Parameters, TheEffectiveFileNamesFilesWhereTheRunFoundThem) {
  // A case in another folder names its kinematics beside it; params_used.ini, written in the
  // run's folder and read from there by `wingbeat post`, must name the same file.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wingbeat_effective_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "kin.ini") << "; not read here\n";
  const std::string text = std::string(kMinimal) + "[Penalization]\niPenalization=1;\niMask=Insect;\n"
                           "[Insects]\nFlappingMotion_left=from_file::kin.ini;\n";
  std::ofstream(dir / "case.ini") << text;
  const Parameters p = Parameters::load((dir / "case.ini").string());
  const std::string absolute = fs::absolute(dir / "kin.ini").lexically_normal().string();
  EXPECT_NE(p.effective_ini().find("FlappingMotion_left=from_file::" + absolute + ";"), std::string::npos)
      << p.effective_ini();
  EXPECT_NE(p.effective_ini().find("FlappingMotion_right=none;"), std::string::npos);  // not a file: as it was
  fs::remove_all(dir);
}
