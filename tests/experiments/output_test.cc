// The experiments' CSV and page helpers.
#include "experiments/workbench/output.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/experiments/experiment_outputs.h"
#include "tests/test_support.h"

namespace roadcalib::experiments {
namespace {

using test::ReadText;

TEST(CsvTable, WritesTheHeaderAndQuotesOnlyWhatNeedsIt) {
  CsvTable table({"name", "value"});
  table.AddRow({"a", Number(0.125)});
  table.AddRow({"b,c \"d\"", Number(NAN)});
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_THROW(table.AddRow({"too", "many", "cells"}), std::invalid_argument);
  const auto file = roadcalib::test::ScratchDir("csv_table") / "t.csv";
  table.Write(file);
  EXPECT_EQ(ReadText(file), "name,value\na,0.125\n\"b,c \"\"d\"\"\",nan\n");
  EXPECT_THROW(table.Write("/nonexistent/folder/t.csv"), std::runtime_error);
}

TEST(ExperimentPage, EscapesTextAndLinksFilesByName) {
  ExperimentPage page("A <b> test", "intro & more");
  page.Figure("plot.png", "caption");
  page.Table({"x"}, {{"1 < 2"}});
  page.DataFiles({"/some/where/data.csv"});
  const auto file = roadcalib::test::ScratchDir("experiment_page") / "p.html";
  page.Write(file);
  const std::string html = ReadText(file);
  EXPECT_NE(html.find("<h1>A &lt;b&gt; test</h1>"), std::string::npos);
  EXPECT_NE(html.find("intro &amp; more"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"plot.png\""), std::string::npos);
  EXPECT_NE(html.find("<td>1 &lt; 2</td>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"data.csv\">"), std::string::npos);
}

}  // namespace
}  // namespace roadcalib::experiments
