// Helpers shared by the test programs: the reference file and the checks of Invalid_input.

#ifndef AG_TEST_SUPPORT_H
#define AG_TEST_SUPPORT_H

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace ag_test {

// ../shared/reference/reference_cases.json, parsed once; nullptr if missing or unreadable.
inline const nlohmann::json* reference()
{
  static nlohmann::json j;
  static bool loaded = false, ok = false;
  if(!loaded) {
    loaded = true;
    std::ifstream in(std::string(AG_SHARED_DIR) + "/reference/reference_cases.json");
    if(in) {
      j = nlohmann::json::parse(in, nullptr, false);
      ok = !j.is_discarded();
    }
  }
  return ok ? &j : nullptr;
}

// The message of the Invalid_input that `f` throws, or a marker if it throws something else or nothing.
template <class F>
std::string thrown_message(F f)
{
  try {
    f();
  } catch(const CGAL::Anisotropic_geodesic::Invalid_input& e) {
    return e.what();
  } catch(...) {
    return "<an exception other than Invalid_input>";
  }
  return "<no exception>";
}

} // namespace ag_test

// Binds `ref` to the reference file; a missing file fails the test (it never passes silently).
#define AG_REQUIRE_REFERENCE()                                                              \
  const nlohmann::json* ref_ptr = ag_test::reference();                                     \
  if(ref_ptr == nullptr)                                                                    \
    FAIL() << "reference_cases.json not found under " AG_SHARED_DIR "/reference";           \
  const nlohmann::json& ref = *ref_ptr

// `expr` throws Invalid_input whose message contains `substring`. `expr` is evaluated as
// `(void)(expr)` so that `AG::Sphere<Traits>(x)` is not parsed as a declaration of `x`.
#define AG_EXPECT_INVALID(expr, substring)                                                        \
  do {                                                                                            \
    EXPECT_THROW((void)(expr), CGAL::Anisotropic_geodesic::Invalid_input);                        \
    EXPECT_THAT(ag_test::thrown_message([&] { (void)(expr); }), ::testing::HasSubstr(substring)); \
  } while(0)

#endif // AG_TEST_SUPPORT_H
