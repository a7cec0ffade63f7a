// The writers of --format (apps/output_format.hpp) on hand-made rows: the expected text is
// written out here, from RFC 8259 (JSON) and the documented table layout.
#include "output_format.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using ftk::app::CsvRow;

TEST(OutputFormat, JsonNumbersAreTheCellsAsWritten) {
  for (const char* number : {"0", "-0", "7", "-12", "0.5", "25.132741228718345", "1e-16", "1e+20",
                             "-2.5E-3", "6.283185307179586"})
    EXPECT_TRUE(ftk::app::detail::is_json_number(number)) << number;
  // Not JSON numbers (RFC 8259 §6): so these cells would be quoted as strings.
  for (const char* text : {"", "-", ".5", "1.", "01", "+1", "1e", "0x10", "inf", "nan", "on",
                           "coordinate", "nlopt:bobyqa", "no-improvement", "1,2", " 1"})
    EXPECT_FALSE(ftk::app::detail::is_json_number(text)) << text;
}

TEST(OutputFormat, JsonObjectQuotesStringsAndWritesEmptyCellsAsNull) {
  const CsvRow row = {{"dof", "4"},
                      {"task", "position"},
                      {"size_rad", "14.67"},
                      {"min_cond", ""},
                      {"note", "a \"b\" \\ c\td"}};
  EXPECT_EQ(ftk::app::format_json_object(row),
            "{\"dof\": 4, \"task\": \"position\", \"size_rad\": 14.67, \"min_cond\": null, "
            "\"note\": \"a \\\"b\\\" \\\\ c\\u0009d\"}\n");
}

TEST(OutputFormat, JsonArrayHasOneObjectPerRow) {
  const std::vector<CsvRow> rows = {{{"design", "1"}, {"status", "optimal"}},
                                    {{"design", "2"}, {"status", "budget"}}};
  EXPECT_EQ(ftk::app::format_json_array(rows),
            "[\n {\"design\": 1, \"status\": \"optimal\"},\n"
            " {\"design\": 2, \"status\": \"budget\"}\n]\n");
  EXPECT_EQ(ftk::app::format_json_array({}), "[]\n");
}

TEST(OutputFormat, ASingleRowIsTransposed) {
  const CsvRow row = {{"dof", "4"}, {"optimal_size_rad", "25.1"}, {"size_eq7_rad", ""}};
  EXPECT_EQ(ftk::app::format_table({row}),
            "dof               4\n"
            "optimal_size_rad  25.1\n"
            "size_eq7_rad      -\n");
}

TEST(OutputFormat, SeveralRowsAreAlignedColumns) {
  const std::vector<CsvRow> rows = {{{"design", "1"}, {"status", "optimal"}, {"size_rad", "25.1"}},
                                    {{"design", "10"}, {"status", "budget"}, {"size_rad", ""}}};
  EXPECT_EQ(ftk::app::format_table(rows),
            "design  status   size_rad\n"
            "1       optimal  25.1\n"
            "10      budget   -\n");
}

TEST(OutputFormat, CsvIsTheCellsAsTheyAre) {
  const std::vector<CsvRow> rows = {{{"a_1_m", "0.5"}, {"min_cond", ""}, {"limits", "off"}}};
  EXPECT_EQ(ftk::app::format_rows(ftk::app::OutputFormat::csv, rows, true),
            "a_1_m,min_cond,limits\n0.5,,off\n");
  EXPECT_EQ(ftk::app::format_rows(ftk::app::OutputFormat::json, rows, true),
            "{\"a_1_m\": 0.5, \"min_cond\": null, \"limits\": \"off\"}\n");
  EXPECT_EQ(ftk::app::format_rows(ftk::app::OutputFormat::json, rows, false),
            "[\n {\"a_1_m\": 0.5, \"min_cond\": null, \"limits\": \"off\"}\n]\n");
}

TEST(OutputFormat, ColumnsHelpIsAnAlignedTable) {
  EXPECT_EQ(ftk::app::columns_help("Columns:", {{"x_m, y_m", "m", "tool position"},
                                                {"theta_i_deg", "deg", "configuration"}}),
            "Columns:\n"
            "  x_m, y_m     m    tool position\n"
            "  theta_i_deg  deg  configuration\n");
}

}  // namespace
