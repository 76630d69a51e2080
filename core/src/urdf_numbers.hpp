#pragma once
// Strict check of the numbers in a URDF text. urdfdom reads some attributes
// leniently (a mass of "one" becomes 0, "nan" may pass), so every numeric
// attribute the model uses is checked here first, naming its element.

#include <string>

namespace catchopt::detail {

/// Throws ModelError("<source>: <link|joint 'name'> <element attr="...">: ...")
/// for a value that is not a finite number (or a wrong count of them), and
/// ModelError("<source>: not XML: ...") for text TinyXML cannot parse.
void checkUrdfNumbers(const std::string& xml, const std::string& source_name);

}  // namespace catchopt::detail
