// The wire codec: a value encoded and decoded is the same value bit for bit (NaN payloads, -0, strings with
// NULs, nested lists), and damaged bytes are an error, never a value.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "seahop/parallel/wire.h"

namespace seahop::wire {
namespace {

enum class Kind : uint8_t { a = 3, b = 200 };

struct Leaf {
  double v = 0;
  std::string name;
};

struct Tree {
  Kind kind = Kind::a;
  int count = 0;
  std::vector<double> values;
  std::vector<std::array<double, 3>> points;
  std::vector<std::string> notes;
  std::vector<Leaf> leaves;
  Leaf root;
};

struct LeafCodec {
  template <class IO, class L>
  static void fields(IO& io, L& l) {
    io.raw(l.v);
    io.str(l.name);
  }
};

struct TreeCodec {
  template <class IO, class T>
  static void fields(IO& io, T& t) {
    io.raw(t.kind);
    io.raw(t.count);
    io.vec(t.values);
    io.vec(t.points);
    io.strings(t.notes);
    io.template list<LeafCodec>(t.leaves);
    io.template with<LeafCodec>(t.root);
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Tree sample() {
  Tree t;
  t.kind = Kind::b;
  t.count = -7;
  const double quiet_nan_with_payload = [] {
    uint64_t u = 0x7ff8000000000123ull;
    double d;
    std::memcpy(&d, &u, sizeof d);
    return d;
  }();
  t.values = {-0.0, quiet_nan_with_payload, std::numeric_limits<double>::infinity(), 0.1 + 0.2, 5e-324};
  t.points = {{1, 2, 3}, {-4, 5.5, 1e300}};
  t.notes = {"", std::string("nul\0inside", 10), "line\nbreak"};
  t.leaves = {{1.5, "x"}, {-2.25, ""}};
  t.root = {M_PI, "root"};
  return t;
}

TEST(Wire, RoundTripIsBitExact) {
  const Tree t = sample();
  const Tree back = decode<TreeCodec, Tree>(encode<TreeCodec>(t));
  EXPECT_EQ(back.kind, t.kind);
  EXPECT_EQ(back.count, t.count);
  ASSERT_EQ(back.values.size(), t.values.size());
  for (size_t i = 0; i < t.values.size(); ++i) EXPECT_TRUE(same_bits(back.values[i], t.values[i])) << i;
  EXPECT_EQ(back.points, t.points);
  EXPECT_EQ(back.notes, t.notes);
  ASSERT_EQ(back.leaves.size(), 2u);
  EXPECT_TRUE(same_bits(back.leaves[1].v, -2.25));
  EXPECT_EQ(back.leaves[0].name, "x");
  EXPECT_TRUE(same_bits(back.root.v, M_PI));
  EXPECT_EQ(back.root.name, "root");
  // Encoding the decoded value gives the same bytes: the field list is the same in both directions.
  EXPECT_EQ(encode<TreeCodec>(back), encode<TreeCodec>(t));
}

TEST(Wire, EmptyValuesRoundTrip) {
  const Tree back = decode<TreeCodec, Tree>(encode<TreeCodec>(Tree{}));
  EXPECT_TRUE(back.values.empty() && back.points.empty() && back.notes.empty() && back.leaves.empty());
  EXPECT_EQ(back.root.name, "");
}

TEST(Wire, TruncatedOrOverlongBytesAreAnError) {
  const std::string bytes = encode<TreeCodec>(sample());
  for (size_t cut = 0; cut < bytes.size(); ++cut)
    EXPECT_THROW((decode<TreeCodec, Tree>(bytes.substr(0, cut))), std::runtime_error) << "cut at " << cut;
  EXPECT_THROW((decode<TreeCodec, Tree>(bytes + "x")), std::runtime_error);
  // A length that claims more than the message holds is refused before anything is allocated.
  std::string huge(sizeof(uint64_t), '\xff');
  EXPECT_THROW((decode<LeafCodec, Leaf>(std::string(sizeof(double), '\0') + huge)), std::runtime_error);
}

}  // namespace
}  // namespace seahop::wire
