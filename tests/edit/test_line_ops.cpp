// The operator's line tools: each does what it says (checked against geometry
// worked out by hand), reverts bit for bit, and random sequences undo exactly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

#include "core/errors.h"
#include "edges/edge_types.h"
#include "edit/line_ops.h"
#include "edit/line_set.h"

namespace seamline::edit {
namespace {

// Three planes (a floor z = 0 and two walls x = 0, y = 0) and the seams between
// them, plus a line crossing the first one, as a detection would give them.
edges::EdgeResult detection() {
  edges::EdgeResult r;
  auto plane = [&](int id, Eigen::Vector3d n) {
    edges::Plane p;
    p.id = id;
    p.model.normal = n;
    p.model.d = 0;
    r.planes.push_back(p);
  };
  plane(0, Eigen::Vector3d::UnitZ());
  plane(1, Eigen::Vector3d::UnitX());
  plane(2, Eigen::Vector3d::UnitY());
  auto seam = [&](int uid, Eigen::Vector3d a, Eigen::Vector3d b, int p, int q, bool concave) {
    edges::EdgeLine l;
    l.id = static_cast<int>(r.lines.size());
    l.uid = uid;
    l.p0 = a;
    l.p1 = b;
    l.planes = {p, q};
    l.angle_deg = 90;
    l.concave = concave;
    r.lines.push_back(l);
  };
  seam(0, {0, 0, 0}, {0.3, 0, 0}, 0, 2, true);          // along x
  seam(1, {0, 0, 0}, {0, 0.2, 0}, 0, 1, true);          // along y
  seam(2, {0, 0, 0}, {0, 0, 0.25}, 1, 2, true);         // up the corner
  seam(3, {0.1, -0.1, 0}, {0.1, 0.1, 0}, 0, 1, false);  // crosses seam 0 at x = 0.1
  r.next_line_uid = 4;
  r.complete = true;
  return r;
}

LineSet base() { return LineSet::fromDetection(detection(), {}); }

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}

// Applies, checks with `check`, reverts and compares with the original bit for bit.
template <class Check> void roundTrip(const LineEdit& e, Check check) {
  LineSet s = base();
  const LineSet original = s;
  e.apply(s);
  check(s);
  e.revert(s);
  EXPECT_TRUE(s == original) << e.text();
}

TEST(LineSet, FromDetectionKeepsConcaveLines) {
  const LineSet s = base();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_TRUE(s.find(0)->kept);
  EXPECT_FALSE(s.find(3)->kept);  // convex: dropped at first
  expectNear(s.find(0)->normals[1], Eigen::Vector3d::UnitY());
  EXPECT_EQ(s.find(0)->detected_p1, s.find(0)->p1);
}

TEST(LineOps, TranslateByAVectorAndAlongTheLinesAxes) {
  roundTrip(translate(base(), {0, 1}, {0.01, 0.02, 0.03}), [](const LineSet& s) {
    expectNear(s.find(0)->p1, {0.31, 0.02, 0.03});
    expectNear(s.find(1)->p0, {0.01, 0.02, 0.03});
    EXPECT_TRUE(s.find(0)->edited);
    EXPECT_FALSE(s.find(2)->edited);
  });
  roundTrip(translateAlong(base(), 0, Axis::Direction, 0.05), [](const LineSet& s) {
    expectNear(s.find(0)->p0, {0.05, 0, 0});
  });
  roundTrip(translateAlong(base(), 0, Axis::Normal1, -0.004), [](const LineSet& s) {
    expectNear(s.find(0)->p0, {0, -0.004, 0});  // plane 2's normal is +y
  });
}

TEST(LineOps, RotateAboutEachPivot) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  roundTrip(rotate(base(), {0}, z, M_PI / 2, {Pivot::Kind::Start, {}}), [](const LineSet& s) {
    expectNear(s.find(0)->p1, {0, 0.3, 0});
  });
  roundTrip(rotate(base(), {0}, z, M_PI, {Pivot::Kind::Middle, {}}), [](const LineSet& s) {
    expectNear(s.find(0)->p0, {0.3, 0, 0});
    expectNear(s.find(0)->p1, {0, 0, 0});
  });
  roundTrip(rotate(base(), {0}, z, M_PI / 2, {Pivot::Kind::End, {}}), [](const LineSet& s) {
    expectNear(s.find(0)->p0, {0.3, -0.3, 0});
  });
  roundTrip(rotate(base(), {1}, z, -M_PI / 2, {Pivot::Kind::Point, {0.1, 0, 0}}), [](const LineSet& s) {
    expectNear(s.find(1)->p0, {0.1, 0.1, 0});
    expectNear(s.find(1)->p1, {0.3, 0.1, 0});
  });
}

TEST(LineOps, SetLengthKeepsTheAnchor) {
  roundTrip(setLength(base(), 0, 0.1, Anchor::Start), [](const LineSet& s) { expectNear(s.find(0)->p1, {0.1, 0, 0}); });
  roundTrip(setLength(base(), 0, 0.1, Anchor::End), [](const LineSet& s) { expectNear(s.find(0)->p0, {0.2, 0, 0}); });
  roundTrip(setLength(base(), 0, 0.1, Anchor::Middle), [](const LineSet& s) {
    expectNear(s.find(0)->p0, {0.1, 0, 0});
    expectNear(s.find(0)->p1, {0.2, 0, 0});
    EXPECT_NEAR(s.find(0)->length(), 0.1, 1e-15);
  });
  EXPECT_THROW(setLength(base(), 0, 0, Anchor::Start), Error);
  EXPECT_THROW(setLength(base(), 0, std::nan(""), Anchor::Start), Error);
}

TEST(LineOps, MoveEndpointAndDelete) {
  roundTrip(moveEndpoint(base(), 2, End::Second, {0, 0, 0.3}), [](const LineSet& s) {
    expectNear(s.find(2)->p1, {0, 0, 0.3});
  });
  EXPECT_THROW(moveEndpoint(base(), 2, End::Second, {0, 0, 0}), Error);  // zero length
  roundTrip(remove(base(), {1, 3}), [](const LineSet& s) {
    EXPECT_EQ(s.size(), 2u);
    EXPECT_EQ(s.find(1), nullptr);
    ASSERT_EQ(s.deleted().size(), 2u);
  });
  EXPECT_THROW(remove(base(), {42}), Error);
}

TEST(LineOps, TrimCrossingLinesToTheirIntersection) {
  // Seam 3 crosses seam 0 at (0.1, 0, 0): both end there, within 0.1 mm (exactly, here).
  roundTrip(trimBoth(base(), 0, 3), [](const LineSet& s) {
    expectNear(s.find(0)->p0, {0.1, 0, 0}, 1e-4);
    expectNear(s.find(0)->p1, {0.3, 0, 0});
    expectNear(s.find(3)->p1, {0.1, 0, 0}, 1e-4);  // both ends 0.1 away: the second moves
  });
  // Extending: seam 1 shortened, then extended back to seam 3's line (x = 0.1 is not on it: parallel?)
  EXPECT_THROW(trimToLine(base(), 1, 3), Error);  // both along y: parallel
  roundTrip(trimToLine(base(), 3, 2), [](const LineSet& s) {
    // Seam 3's line (x = 0.1, z = 0) comes closest to the z axis at (0.1, 0, 0).
    expectNear(s.find(3)->p1, {0.1, 0, 0}, 1e-12);
  });
  edges::PlaneModel wall;
  wall.normal = Eigen::Vector3d::UnitX();
  wall.d = -0.25;  // x = 0.25
  roundTrip(trimToPlane(base(), 0, wall), [](const LineSet& s) { expectNear(s.find(0)->p1, {0.25, 0, 0}); });
}

TEST(LineOps, SplitAndMergeAreInverseInGeometry) {
  LineSet s = base();
  const LineSet original = s;
  const LineEdit cut = split(s, 0, {0.12, 0.001, 0});
  cut.apply(s);
  ASSERT_EQ(s.size(), 5u);
  const int a = kHandUidBase, b = kHandUidBase + 1;
  expectNear(s.find(a)->p1, {0.12, 0, 0});
  expectNear(s.find(b)->p0, {0.12, 0, 0});
  EXPECT_EQ(s.find(a)->origin, 0);
  EXPECT_EQ(s.find(a)->source, LineSource::Hand);
  EXPECT_EQ(s.deleted().front().uid, 0);  // the detected seam stays deleted
  const LineEdit join = merge(s, a, b);
  join.apply(s);
  const EditableLine* m = s.find(kHandUidBase + 2);
  ASSERT_TRUE(m);
  expectNear(m->p0, {0, 0, 0});
  expectNear(m->p1, {0.3, 0, 0});
  join.revert(s);
  cut.revert(s);
  EXPECT_TRUE(s == original);
  EXPECT_THROW(merge(base(), 0, 1), Error);            // 90 deg apart
  EXPECT_THROW(split(base(), 0, {0.5, 0, 0}), Error);  // beyond the end
}

// Two collinear lines 1 m apart are two seams, not one: merge refuses a gap along
// the direction beyond MergeLimits::max_gap (50 mm), and joins pieces closer than it.
TEST(LineOps, MergeRefusesAGapAlongTheSeam) {
  LineSet s = base();
  const LineEdit far = addLine(s, {1.3, 0, 0}, {1.5, 0, 0});  // on seam 0's line, 1 m beyond its end at 0.3
  far.apply(s);
  try {
    merge(s, 0, kHandUidBase);
    FAIL() << "merged across 1 m";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1000.0 mm apart along the seam"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("H1"), std::string::npos) << "hand lines by their label: " << e.what();
  }
  LineSet t = base();
  const LineEdit near = addLine(t, {0.34, 0, 0}, {0.5, 0, 0});  // 40 mm beyond: a tack's gap
  near.apply(t);
  merge(t, 0, kHandUidBase).apply(t);
  const EditableLine* m = t.find(kHandUidBase + 1);
  ASSERT_TRUE(m);
  expectNear(m->p1, {0.5, 0, 0});
  t = base();
  near.apply(t);
  MergeLimits tight;
  tight.max_gap = 0.03;
  EXPECT_THROW(merge(t, 0, kHandUidBase, tight), Error);
}

TEST(LineOps, AddAndSnap) {
  roundTrip(addLine(base(), {0.3, 0, 0}, {0.3, 0.2, 0}), [](const LineSet& s) {
    const EditableLine* h = s.find(kHandUidBase);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->source, LineSource::Hand);
    EXPECT_NEAR(h->length(), 0.2, 1e-15);
  });
  EXPECT_THROW(addLine(base(), {1, 1, 1}, {1, 1, 1}), Error);
  // Seam 3's first end (0.1, -0.1, 0) snaps to a corner 3 mm away, not to a line end 0.1 m away.
  roundTrip(snapEndpoint(base(), 3, End::First, {{0.1, -0.103, 0}}, 0.01), [](const LineSet& s) {
    expectNear(s.find(3)->p0, {0.1, -0.103, 0});
  });
  EXPECT_THROW(snapEndpoint(base(), 3, End::First, {}, 0.01), Error);
  // Both ends at once: the first to the corner, the second to nothing (it stays).
  roundTrip(snapEnds(base(), 3, {{0.1, -0.103, 0}}, 0.01), [](const LineSet& s) {
    expectNear(s.find(3)->p0, {0.1, -0.103, 0});
    expectNear(s.find(3)->p1, {0.1, 0.1, 0});
  });
}

TEST(LineOps, RandomSequencesUndoBitForBit) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::size_t applied = 0;
  for (int trial = 0; trial < 50; ++trial) {
    LineSet s = base();
    const LineSet original = s;
    std::vector<LineEdit> edits;
    std::vector<LineSet> states;
    for (int step = 0; step < 40; ++step) {
      const auto& lines = s.lines();
      if (lines.empty()) break;
      const int a = lines[rng() % lines.size()].uid;
      const int b = lines[rng() % lines.size()].uid;
      const EditableLine& la = *s.find(a);
      try {
        switch (rng() % 9) {
          case 0: edits.push_back(translate(s, {a}, {u(rng), u(rng), u(rng)})); break;
          case 1:
            edits.push_back(rotate(s, {a, b}, {u(rng), u(rng), 1}, u(rng) * 20, {Pivot::Kind::Middle, {}}));
            break;
          case 2: edits.push_back(setLength(s, a, 0.05 + std::abs(u(rng)), Anchor::Middle)); break;
          case 3: edits.push_back(moveEndpoint(s, a, End::Second, la.p1 + Eigen::Vector3d(u(rng), u(rng), 0))); break;
          case 4: edits.push_back(split(s, a, 0.5 * (la.p0 + la.p1))); break;
          case 5: edits.push_back(trimBoth(s, a, b)); break;
          case 6: edits.push_back(addLine(s, {u(rng), u(rng), 0}, {u(rng), u(rng), 0.1})); break;
          case 7: edits.push_back(remove(s, {a})); break;
          default: edits.push_back(translateAlong(s, a, Axis::Direction, u(rng))); break;
        }
      } catch (const Error&) {
        continue;  // not applicable here (parallel, too short, ...): nothing changed
      }
      states.push_back(s);
      edits.back().apply(s);
    }
    const LineSet end = s;
    for (std::size_t k = edits.size(); k-- > 0;) {
      edits[k].revert(s);
      ASSERT_TRUE(s == states[k]) << "trial " << trial << " after undoing " << edits[k].text();
    }
    ASSERT_TRUE(s == original);
    for (const auto& e : edits) e.apply(s);
    ASSERT_TRUE(s == end) << "redo all";
    applied += edits.size();
  }
  EXPECT_GT(applied, 1000u) << "too few edits applied to mean anything";
}

TEST(LineSet, EditsSurviveReDetection) {
  LineSet s = base();
  translate(s, {1}, {0, 0, 0.002}).apply(s);        // edited
  remove(s, {2}).apply(s);                          // deleted
  addLine(s, {0.5, 0, 0}, {0.5, 0.1, 0}).apply(s);  // by hand
  s.setKept(3, true);
  // The same seams found again, slightly moved, in another order, and seam 0 gone.
  edges::EdgeResult again = detection();
  again.lines.erase(again.lines.begin());
  for (auto& l : again.lines) l.p1 += Eigen::Vector3d(0, 0, 1e-4);
  std::reverse(again.lines.begin(), again.lines.end());
  // Seam 0 was not edited: it goes without a word. Edit it, and it is listed and kept by hand.
  translate(s, {0}, {0.001, 0, 0}).apply(s);
  std::vector<EditableLine> unmatched;
  const LineSet next = LineSet::fromDetection(again, s, &unmatched);
  expectNear(next.find(1)->p0, {0, 0, 0.002});  // the edit stays
  EXPECT_TRUE(next.find(1)->edited);
  expectNear(next.find(1)->detected_p1, {0, 0.2, 1e-4});
  EXPECT_EQ(next.find(2), nullptr);  // still deleted
  EXPECT_EQ(next.deleted().size(), 1u);
  EXPECT_TRUE(next.find(3)->kept);       // the operator's choice
  EXPECT_TRUE(next.find(kHandUidBase));  // the hand line
  ASSERT_EQ(unmatched.size(), 1u);       // edited seam 0, gone from the detection
  EXPECT_EQ(unmatched.front().origin, 0);
  EXPECT_TRUE(next.find(unmatched.front().uid));
}

TEST(LineSet, RestoreFindsSavedSeamsByWhereTheyWereDetected) {
  LineSet s = base();
  translate(s, {1}, {0, 0, 0.002}).apply(s);
  remove(s, {2}).apply(s);
  s.setKept(3, true);
  // A fresh detection of the same cloud numbers the seams differently.
  edges::EdgeResult fresh = detection();
  for (auto& l : fresh.lines) l.uid += 10;
  std::vector<EditableLine> unmatched;
  const LineSet r = LineSet::restore(s.lines(), s.deleted(), s.nextHandUid(), fresh, &unmatched);
  EXPECT_TRUE(unmatched.empty());
  ASSERT_EQ(r.size(), 3u);
  expectNear(r.find(11)->p0, {0, 0, 0.002});
  EXPECT_EQ(r.find(12), nullptr);
  EXPECT_TRUE(r.find(13)->kept);
}

}  // namespace
}  // namespace seamline::edit
