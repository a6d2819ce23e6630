// `mdn eval --split validation` (eval/evaluation.hpp): every method is measured on the validation
// windows, the same windows as measuring the method directly on the validation clips, and not the
// test ones; the tables say which split they are from; an unknown split is refused.
#include <gtest/gtest.h>

#include "mdn/denoise/registry.hpp"
#include "mdn/eval/evaluation.hpp"
#include "mdn/io/input_error.hpp"
#include "support/test_support.hpp"

using namespace mdn;

TEST(EvaluationSplit, ValidationMeasuresTheValidationWindows) {
  MDN_REQUIRE_DATA(data);
  const MethodRegistry registry = test::classical_registry();
  EvalOptions o;
  o.registry = &registry;
  o.data = test::small_cmu_data(data);
  o.methods = {"gaussian:sigma=1"};
  o.windows = 6;
  o.quiet = true;
  const auto on_test = run_evaluation(o);
  o.split = "validation";
  const auto on_val = run_evaluation(o);
  ASSERT_EQ(on_val.size(), 1u);
  ASSERT_EQ(on_val[0].rows.size(), 1u);

  const SplitClips clips = load_split_clips(o.data, true, true);
  WindowSetSpec spec = on_val[0].spec;
  const WindowSet vset = build_window_set(clips.validation, clips.joints, spec);
  auto gauss = registry.make("gaussian:sigma=1");
  const MethodRow direct = evaluate_method(*gauss, vset);
  EXPECT_DOUBLE_EQ(on_val[0].rows[0].mse, direct.mse);
  EXPECT_DOUBLE_EQ(on_val[0].rows[0].mpjpe_mm, direct.mpjpe_mm);
  EXPECT_NE(on_test[0].rows[0].mse, direct.mse);
  EXPECT_NE(markdown_table(on_val[0]).find("validation split"), std::string::npos);
  EXPECT_EQ(markdown_table(on_test[0]).find("validation split"), std::string::npos);
  EXPECT_EQ(tables_json(on_val, o).at("split"), "validation");

  o.split = "train";
  EXPECT_THROW(run_evaluation(o), InputError);
}
