// Small text helpers the tests share.
#pragma once

#include <string>

namespace activa::test {

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace activa::test
