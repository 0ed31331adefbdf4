// Quality levels (quality_presets.h): the text form round-trips and names what is
// wrong; the presets exist and lie on the Pareto front of the shipped measured
// table; the error budget's form; the picker returns the cheapest row that meets
// a budget and, when none does, names the budget and the best achievable; the
// table's JSON has exactly the bench's keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atmosphere/quality_presets.h"

namespace {

using atmosphere::ErrorBudget;
using atmosphere::QualityMeasurement;
using atmosphere::RenderQuality;

// --- The text form --------------------------------------------------------------------

TEST(QualityText, DefaultIsTheLibrarysDefaults) {
  const RenderQuality q;
  EXPECT_EQ(q.view_samples, atmosphere::DrawOptions{}.view_samples);
  EXPECT_EQ(q.colour.wavelengths_nm, atmosphere::ColourSettings::spectral().wavelengths_nm);
  const std::string text = atmosphere::to_string(q);
  EXPECT_NE(text.find("colour=spectral24"), std::string::npos) << text;
  EXPECT_NE(text.find("view=32"), std::string::npos) << text;
}

TEST(QualityText, RoundTripsEveryKnob) {
  std::vector<RenderQuality> qualities(6);
  qualities[1].colour = atmosphere::ColourSettings::rgb();
  qualities[1].view_samples = 7;
  qualities[2].settings.sky = atmosphere::SkyMethod::kSkyViewTable;
  qualities[2].settings.sky_view_width = 33;
  qualities[2].settings.sky_view_height = 18;
  qualities[2].settings.sky_view_samples = 5;
  qualities[3].settings.aerial = atmosphere::AerialMethod::kVolume;
  qualities[3].settings.aerial_volume_width = 9;
  qualities[3].settings.aerial_volume_height = 10;
  qualities[3].settings.aerial_volume_depth = 11;
  qualities[3].settings.aerial_volume_samples = 3;
  qualities[3].settings.aerial_volume_max_distance_m = 12500.5;
  qualities[4].settings.transmittance_width = 64;
  qualities[4].settings.transmittance_height = 32;
  qualities[4].settings.transmittance_samples = 77;
  qualities[5].colour.wavelengths_nm = {412.5, 550.0, 700.0};
  for (const RenderQuality& q : qualities) {
    const std::string text = atmosphere::to_string(q);
    const auto parsed = atmosphere::parse_render_quality(text);
    ASSERT_TRUE(parsed.ok()) << text << ": " << parsed.message();
    EXPECT_EQ(atmosphere::to_string(*parsed), text);
    EXPECT_EQ(parsed->view_samples, q.view_samples);
    EXPECT_EQ(parsed->colour.mode, q.colour.mode);
    EXPECT_EQ(parsed->colour.wavelengths_nm, q.colour.wavelengths_nm);
    EXPECT_EQ(parsed->settings.aerial_volume_max_distance_m,
              q.settings.aerial == atmosphere::AerialMethod::kVolume
                  ? q.settings.aerial_volume_max_distance_m
                  : 0.0);
  }
}

TEST(QualityText, AMethodsKnobsAreWrittenOnlyWhenItIsOn) {
  RenderQuality marched;
  marched.settings.sky = atmosphere::SkyMethod::kMarch;
  marched.settings.aerial = atmosphere::AerialMethod::kMarch;
  RenderQuality q = marched;
  q.settings.sky_view_width = 99;      // the sky's march does not use it
  q.settings.aerial_volume_depth = 7;  // nor the composite's
  EXPECT_EQ(atmosphere::to_string(q), atmosphere::to_string(marched));
  EXPECT_NE(atmosphere::to_string(q), atmosphere::to_string(RenderQuality{}));
}

TEST(QualityText, MissingKeysKeepTheDefaultsInAnyOrder) {
  const auto q = atmosphere::parse_render_quality("aerial=volume8x8x8/4  colour=rgb");
  ASSERT_TRUE(q.ok()) << q.message();
  EXPECT_EQ(q->colour.mode, atmosphere::ColourMode::kRgb);
  EXPECT_EQ(q->settings.aerial, atmosphere::AerialMethod::kVolume);
  EXPECT_EQ(q->settings.aerial_volume_depth, 8);
  EXPECT_EQ(q->view_samples, RenderQuality{}.view_samples);
  EXPECT_EQ(q->settings.sky, atmosphere::QualitySettings{}.sky);
}

TEST(QualityText, ErrorsNameTheKeyAndTheValidForm) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"", "empty"},
      {"view", "not key=value"},
      {"views=3", "unknown key 'views'"},
      {"view=3 view=4", "'view' is given twice"},
      {"view=0", "view=an integer in [1, 1024]"},
      {"view=-3", "view=an integer in [1, 1024]"},
      {"view=1025", "[1, 1024]"},
      {"colour=spectral0", "colour=rgb, spectralN"},
      {"colour=spectral65", "colour=rgb, spectralN"},
      {"colour=spectral:300/500", "outside [360, 830]"},
      {"colour=cmyk", "colour=rgb"},
      {"sky=table96x64", "sky=march or tableWxH/S"},
      {"sky=table96x63/16", "sky_view_height = 63 is odd"},
      {"transmittance=1x256/250", "transmittance_width = 1 is outside [2, 4096]"},
      {"aerial=volume8x8/4", "aerial=march or volumeWxHxD/S"},
      {"aerial=volume8x8x8/4@-5", "aerial=march or volumeWxHxD/S"},
  };
  for (const Case& c : cases) {
    const auto q = atmosphere::parse_render_quality(c.text);
    ASSERT_FALSE(q.ok()) << c.text;
    EXPECT_NE(q.message().find(c.expected), std::string::npos) << c.text << " -> " << q.message();
  }
}

// --- Presets ----------------------------------------------------------------------------

TEST(QualityPresets, NamesAndLookups) {
  EXPECT_EQ(atmosphere::quality_preset_names(),
            (std::vector<std::string>{"fast", "default", "high"}));
  for (const std::string& name : atmosphere::quality_preset_names()) {
    const auto q = atmosphere::quality_preset(name);
    ASSERT_TRUE(q.ok()) << name << ": " << q.message();
    EXPECT_TRUE(atmosphere::validate(q->settings).ok()) << name;
  }
  const auto unknown = atmosphere::quality_preset("ultra");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("'ultra'"), std::string::npos) << unknown.message();
  EXPECT_NE(unknown.message().find("fast, default, high"), std::string::npos) << unknown.message();
}

// --- The shipped table -------------------------------------------------------------------

const QualityMeasurement* row_of(const std::vector<QualityMeasurement>& table,
                                 const std::string& config) {
  for (const QualityMeasurement& m : table) {
    if (m.config == config) return &m;
  }
  return nullptr;
}

constexpr const char* kRegenerate =
    "; regenerate atmosphere/data/quality_table.json with atmosphere-render bench --json "
    "(README: Quality presets and the error budget)";

TEST(ShippedQualityTable, IsReadableAndHasTheDefaultOnce) {
  const auto& table = atmosphere::measured_quality_table();
  ASSERT_FALSE(table.empty()) << "the shipped table is empty or unreadable" << kRegenerate;
  int defaults = 0;
  for (const QualityMeasurement& m : table) {
    EXPECT_TRUE(atmosphere::parse_render_quality(m.config).ok()) << m.config;
    EXPECT_GT(m.ratio, 0.0) << m.config;
    EXPECT_NEAR(m.ratio, m.frame_ms / m.empty_pass_ms, 0.01 * m.ratio) << m.config;
    EXPECT_LE(m.tables_ms, m.frame_ms) << m.config;
    defaults += m.is_default ? 1 : 0;
  }
  EXPECT_EQ(defaults, 1);
  const QualityMeasurement* d = row_of(table, atmosphere::to_string(RenderQuality{}));
  ASSERT_NE(d, nullptr) << "the library's defaults are not in the table (they changed?)"
                        << kRegenerate;
  EXPECT_TRUE(d->is_default);
}

// Every preset is measured; fast and high lie on the front. The default is the
// cheapest configuration that passes the finer tests the bench's suite cannot
// see (tests/test_gpu_continuity.cpp's horizon at sunset, test_gpu_aerial_
// perspective.cpp's 72 views: README, Real time), so cheaper rows may match its
// errors over the suite; it must meet the issue's accuracy targets there.
TEST(ShippedQualityTable, EveryPresetIsMeasuredAndOnTheParetoFront) {
  const auto& table = atmosphere::measured_quality_table();
  const std::vector<bool> front = atmosphere::pareto_front(table);
  for (const std::string& name : atmosphere::quality_preset_names()) {
    const std::string config = atmosphere::to_string(atmosphere::quality_preset(name).value());
    const QualityMeasurement* row = row_of(table, config);
    ASSERT_NE(row, nullptr) << "preset " << name << " (" << config << ") is not measured"
                            << kRegenerate;
    EXPECT_EQ(row->preset.value_or(""), name) << config;
    if (name == "default") {
      EXPECT_LE(row->mean_luminance_error, 0.01);
      EXPECT_LE(row->p99_luminance_error, 0.03);
      EXPECT_LE(row->p99_ciede2000, 2.0);
      continue;
    }
    for (const QualityMeasurement& other : table) {
      EXPECT_FALSE(atmosphere::dominates(other, *row))
          << "preset " << name << " (" << config << ", ratio " << row->ratio
          << ") is off the front: " << other.config << " (ratio " << other.ratio
          << ") is clearly better";
    }
    EXPECT_TRUE(front[static_cast<size_t>(row - table.data())]) << name;
  }
  // The presets are ordered by cost and by error.
  const auto fast = row_of(table, atmosphere::to_string(*atmosphere::quality_preset("fast")));
  const auto high = row_of(table, atmosphere::to_string(*atmosphere::quality_preset("high")));
  const auto normal = row_of(table, atmosphere::to_string(*atmosphere::quality_preset("default")));
  ASSERT_TRUE(fast && high && normal);
  EXPECT_LT(fast->ratio, normal->ratio);
  EXPECT_LT(normal->ratio, high->ratio);
  EXPECT_GT(fast->p99_ciede2000, high->p99_ciede2000);
}

// --- The budget -----------------------------------------------------------------------------

TEST(ErrorBudgetText, FractionsPercentagesAndEveryKey) {
  const auto b = atmosphere::parse_error_budget("mean=1%,p99=0.03,mean_de=0.5,p99_de=2");
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_DOUBLE_EQ(*b->mean_luminance_error, 0.01);
  EXPECT_DOUBLE_EQ(*b->p99_luminance_error, 0.03);
  EXPECT_DOUBLE_EQ(*b->mean_ciede2000, 0.5);
  EXPECT_DOUBLE_EQ(*b->p99_ciede2000, 2.0);
  EXPECT_EQ(atmosphere::to_string(*b), "mean=1%,p99=3%,mean_de=0.5,p99_de=2");
  const auto one = atmosphere::parse_error_budget("p99_de=2");
  ASSERT_TRUE(one.ok());
  EXPECT_FALSE(one->mean_luminance_error.has_value());
}

TEST(ErrorBudgetText, ErrorsNameWhatIsWrong) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"", "empty"},
      {"mean", "not key=value"},
      {"mean=1%,", "'' is not key=value"},
      {"avg=1%", "unknown key 'avg'"},
      {"mean=1%,mean=2%", "'mean' is given twice"},
      {"mean=0", "must be a finite number > 0"},
      {"mean=-1", "must be a finite number > 0"},
      {"mean=nan", "must be a finite number > 0"},
      {"mean=inf", "must be a finite number > 0"},
      {"mean=1e", "must be a finite number > 0"},
      {"mean= 1", "must be a finite number > 0"},
      {"p99_de=2%", "not a percentage"},
  };
  for (const Case& c : cases) {
    const auto b = atmosphere::parse_error_budget(c.text);
    ASSERT_FALSE(b.ok()) << c.text;
    EXPECT_NE(b.message().find(c.expected), std::string::npos) << c.text << " -> " << b.message();
  }
}

// --- The picker --------------------------------------------------------------------------------

QualityMeasurement row(const std::string& view, double ratio, double mean, double p99_de) {
  QualityMeasurement m;
  m.config = "view=" + view;
  m.ratio = ratio;
  m.frame_ms = ratio;
  m.empty_pass_ms = 1.0;
  m.mean_luminance_error = mean;
  m.p99_luminance_error = 2 * mean;
  m.mean_ciede2000 = p99_de / 3;
  m.p99_ciede2000 = p99_de;
  return m;
}

TEST(PickQuality, ChoosesTheCheapestRowThatMeetsTheBudget) {
  const std::vector<QualityMeasurement> table = {
      row("64", 40.0, 0.002, 0.3), row("8", 5.0, 0.05, 6.0), row("16", 10.0, 0.012, 1.5),
      row("24", 20.0, 0.008, 1.9), row("32", 30.0, 0.004, 0.8)};
  ErrorBudget budget;
  budget.mean_luminance_error = 0.01;
  budget.p99_ciede2000 = 2.0;
  const auto choice = atmosphere::pick_quality(budget, table);
  ASSERT_TRUE(choice.ok()) << choice.message();
  EXPECT_EQ(choice->measured.config, "view=24");
  EXPECT_EQ(choice->quality.view_samples, 24);
  // Looser: the cheapest of all; none: the cheapest too.
  budget.mean_luminance_error = 0.1;
  budget.p99_ciede2000 = 10.0;
  EXPECT_EQ(atmosphere::pick_quality(budget, table)->measured.config, "view=8");
  EXPECT_EQ(atmosphere::pick_quality(ErrorBudget{}, table)->measured.config, "view=8");
  // Only the bounded errors count.
  ErrorBudget de_only;
  de_only.p99_ciede2000 = 1.0;
  EXPECT_EQ(atmosphere::pick_quality(de_only, table)->measured.config, "view=32");
}

TEST(PickQuality, AnImpossibleBudgetNamesItAndTheBestAchievable) {
  const std::vector<QualityMeasurement> table = {row("64", 40.0, 0.002, 0.3),
                                                 row("8", 5.0, 0.05, 0.1)};
  ErrorBudget budget;
  budget.mean_luminance_error = 0.001;
  budget.p99_ciede2000 = 0.2;
  const auto choice = atmosphere::pick_quality(budget, table);
  ASSERT_FALSE(choice.ok());
  const std::string& m = choice.message();
  EXPECT_NE(m.find("mean=0.1%,p99_de=0.2"), std::string::npos) << m;
  EXPECT_NE(m.find("mean relative luminance error 0.2% (view=64)"), std::string::npos) << m;
  EXPECT_NE(m.find("p99 CIEDE2000 0.1 (view=8)"), std::string::npos) << m;
  EXPECT_NE(m.find("the closest: view=64"), std::string::npos) << m;
  EXPECT_FALSE(atmosphere::pick_quality(budget, {}).ok());
}

TEST(PickQuality, TheShippedTableMeetsTheIssuesExampleBudgetCheapest) {
  const auto budget = atmosphere::parse_error_budget("mean=1%,p99_de=2").value();
  const auto& table = atmosphere::measured_quality_table();
  const auto choice = atmosphere::pick_quality(budget);
  bool any = false;
  for (const QualityMeasurement& m : table) any = any || atmosphere::meets(m, budget);
  ASSERT_EQ(choice.ok(), any) << (choice.ok() ? "" : choice.message());
  if (!any) return;
  EXPECT_TRUE(atmosphere::meets(choice->measured, budget));
  for (const QualityMeasurement& m : table) {
    if (atmosphere::meets(m, budget)) {
      EXPECT_GE(m.ratio, choice->measured.ratio) << m.config;
    }
  }
  EXPECT_EQ(atmosphere::to_string(choice->quality), choice->measured.config);
  // Far below anything measured: an error naming the best achievable.
  const auto none = atmosphere::pick_quality(atmosphere::parse_error_budget("p99=1e-9").value());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("best achievable: p99 relative luminance error"), std::string::npos)
      << none.message();
}

// --- The front
// ------------------------------------------------------------------------------------

TEST(ParetoFront, DominanceNeedsAClearMarginAndNothingWorse) {
  const QualityMeasurement base = row("a", 10.0, 0.01, 1.0);
  QualityMeasurement same_cost_better = row("b", 10.0, 0.009, 0.9);
  EXPECT_TRUE(atmosphere::dominates(same_cost_better, base));
  QualityMeasurement slightly_better = row("c", 9.8, 0.0099, 0.99);
  EXPECT_FALSE(atmosphere::dominates(slightly_better, base));  // within the noise
  QualityMeasurement cheaper_but_worse = row("d", 2.0, 0.011, 0.5);
  EXPECT_FALSE(atmosphere::dominates(cheaper_but_worse, base));
  QualityMeasurement cheaper = row("e", 8.9, 0.01, 1.0);
  EXPECT_TRUE(atmosphere::dominates(cheaper, base));
  EXPECT_FALSE(atmosphere::dominates(base, base));
  const std::vector<bool> front = atmosphere::pareto_front({base, same_cost_better, cheaper});
  EXPECT_EQ(front, (std::vector<bool>{false, true, true}));
}

// --- The table's JSON
// -----------------------------------------------------------------------------

TEST(QualityTableJson, RoundTripsWithExactlyTheBenchsKeys) {
  QualityMeasurement a = row("8", 5.123456, 0.0123456, 1.23456);
  a.preset = "fast";
  a.tables_ms = 0.5;
  QualityMeasurement b = row("16", 10.0, 0.001, 0.2);
  b.is_default = true;
  const std::string text = atmosphere::quality_table_to_json({a, b});
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j[0].items()) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"config", "default", "empty_pass_ms", "frame_ms",
                                      "mean_ciede2000", "mean_luminance_error", "p99_ciede2000",
                                      "p99_luminance_error", "quality", "ratio", "tables_ms"}));
  EXPECT_EQ(j[0]["quality"], "fast");
  EXPECT_TRUE(j[1]["quality"].is_null());
  EXPECT_EQ(j[1]["default"], true);
  const auto parsed = atmosphere::parse_quality_table_json(text);
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[0].config, "view=8");
  EXPECT_EQ((*parsed)[0].preset.value_or(""), "fast");
  EXPECT_NEAR((*parsed)[0].ratio, a.ratio, 1e-3 * a.ratio);  // 4 significant digits
  EXPECT_NEAR((*parsed)[0].mean_luminance_error, a.mean_luminance_error, 1e-3 * 0.0124);
  EXPECT_TRUE((*parsed)[1].is_default);
}

TEST(QualityTableJson, ErrorsNameTheRowAndKey) {
  EXPECT_FALSE(atmosphere::parse_quality_table_json("{").ok());
  EXPECT_FALSE(atmosphere::parse_quality_table_json("{}").ok());
  const std::string good = atmosphere::quality_table_to_json({row("8", 5.0, 0.01, 1.0)});
  std::string extra = good;
  extra.replace(extra.find("\"ratio\""), 7, "\"ratiox\"");
  const auto e = atmosphere::parse_quality_table_json(extra);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.message().find("row 0: unknown key 'ratiox'"), std::string::npos) << e.message();
  std::string bad_config = good;
  bad_config.replace(bad_config.find("view=8"), 6, "view=x");
  EXPECT_FALSE(atmosphere::parse_quality_table_json(bad_config).ok());
}

}  // namespace
