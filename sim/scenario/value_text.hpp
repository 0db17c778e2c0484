#pragma once
// Values as text: numbers in their shortest exact form, text quoted where YAML or JSON needs it.
// The YAML writer, the documentation's defaults and the JSON Schema's defaults use these.

#include <string>

namespace ramp::sim::format {

enum class Style { yaml, json };

/// The shortest text that reads back as exactly `v` ("0.33", "1e-09"); ".inf" / "-.inf" in
/// YAML, "null" in JSON for a non-finite value.
std::string number_text(double v, Style style = Style::yaml);

/// `s` as a YAML flow scalar (plain when it reads back as the same text, else double-quoted)
/// or as a JSON string.
std::string text_value(const std::string& s, Style style);

/// "%g" of a number, as messages and the documentation's bounds show it ("inf", no "-0").
std::string num(double v);

}  // namespace ramp::sim::format
