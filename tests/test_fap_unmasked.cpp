// fapkit/streams/fap_unmasked.hpp: what a FAP a frame leaves out means, hold or zero.
#include "fap_text.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_unmasked.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

TEST_CASE("the resolver: hold keeps each FAP's last value (0 before any), zero sets it to 0, records stay") {
  const FapStream s = read_fap_text(mask_line({1, 3}) + "\n0 3 7 40 1 12\n" + mask_line({4}) + "\n1 -6\n", "s");
  for (UnmaskedPolicy policy : {UnmaskedPolicy::hold, UnmaskedPolicy::zero}) {
    CAPTURE(to_string(policy));
    UnmaskedResolver resolver(policy);
    FapFrame first = s.frames[0], second = s.frames[1];
    resolver.resolve(first);
    resolver.resolve(second);
    CHECK(first.value(3) == 12);
    CHECK(first.has(4));
    CHECK(first.value(4) == 0);  // not set yet: neutral either way
    CHECK(second.value(4) == -6);
    CHECK(second.value(3) == (policy == UnmaskedPolicy::hold ? 12 : 0));
    for (int fap = 3; fap <= fap_count; ++fap) CHECK(second.has(fap));
    CHECK(first.viseme == Viseme{3, 7, 40, 1});  // an event, as written
    CHECK_FALSE(second.viseme);
    CHECK_FALSE(second.has(1));
  }
}

TEST_CASE("resolve_unmasked defaults to hold") {
  FapStream s = read_fap_text(mask_line({3}) + "\n0 5\n" + mask_line({}) + "\n1\n", "s");
  resolve_unmasked(s);
  CHECK(s.frames[1].value(3) == 5);
  CHECK(s.frames[1].mask.count() == 66);
}
