#pragma once
// Whole-file reads for assertions and failure messages in tests.

#include <string>

namespace trackgym::testing {

// The file's contents; empty if it cannot be read (the test's assertions say why it matters).
std::string ReadTextFile(const std::string& path);

}  // namespace trackgym::testing
