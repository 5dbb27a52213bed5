#pragma once
// Stamps that files carry: when they were written (UTC) and by which version of SemGrasp. Here, at
// the bottom, because maps, databases and reports all write them.
#include <string>

namespace semgrasp {

// "2026-12-13T01:02:03Z"
std::string utcTimestamp();
std::string programVersion();

}  // namespace semgrasp
