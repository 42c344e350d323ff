// Geometry of fix periodic/sector (which face a grain crossed, which grains are imaged, the
// rotations) and the detection of 3-vectors in contact-history names.
#include <cmath>
#include <gtest/gtest.h>
#include "sector/history_layout.h"
#include "sector/sector_geometry.h"

using Wetgran::SectorGeometry;

namespace {

void polar(const SectorGeometry &g, double r, double deg, double *x)
{
    x[0] = g.cx() + r * std::cos(deg * M_PI / 180.0);
    x[1] = g.cy() + r * std::sin(deg * M_PI / 180.0);
    x[2] = 0.5;
}

} // namespace

TEST(SectorGeometry, CrossedFace)
{
    const SectorGeometry g(0.1, -0.2, 30.0, 45.0, 0.01);  // [30, 75) degrees about (0.1, -0.2)
    double x[3];
    polar(g, 0.05, 31.0, x);
    EXPECT_EQ(g.crossedFace(x), 0);
    polar(g, 0.05, 74.9, x);
    EXPECT_EQ(g.crossedFace(x), 0);
    polar(g, 0.05, 75.1, x);
    EXPECT_EQ(g.crossedFace(x), +1);   // left through face 2
    polar(g, 0.05, 29.9, x);
    EXPECT_EQ(g.crossedFace(x), -1);   // left through face 1
    polar(g, 0.05, 30.0 + 45.0 + 0.5 * 315.0 - 1.0, x);
    EXPECT_EQ(g.crossedFace(x), +1);   // the complement is split at its middle
    polar(g, 0.05, 30.0 + 45.0 + 0.5 * 315.0 + 1.0, x);
    EXPECT_EQ(g.crossedFace(x), -1);
}

TEST(SectorGeometry, RotationMapsOneFaceOntoTheOther)
{
    const SectorGeometry g(0.1, -0.2, 30.0, 45.0, 0.01);
    double x[3], y[3];
    polar(g, 0.05, 76.0, x);   // 1 degree past face 2
    g.rotatePoint(x, -1);
    polar(g, 0.05, 31.0, y);   // 1 degree past face 1, inside
    EXPECT_NEAR(x[0], y[0], 1e-15);
    EXPECT_NEAR(x[1], y[1], 1e-15);
    EXPECT_EQ(x[2], 0.5);
    EXPECT_EQ(g.crossedFace(x), 0);
    g.rotatePoint(x, +1);
    polar(g, 0.05, 76.0, y);
    EXPECT_NEAR(x[0], y[0], 1e-15);
    EXPECT_NEAR(x[1], y[1], 1e-15);

    double v[3] = {1.0, 0.0, 3.0};
    g.rotateVector(v, +1);
    EXPECT_NEAR(v[0], std::cos(M_PI / 4), 1e-15);
    EXPECT_NEAR(v[1], std::sin(M_PI / 4), 1e-15);
    EXPECT_EQ(v[2], 3.0);
}

TEST(SectorGeometry, GhostBandsAndFaceDistances)
{
    const SectorGeometry g(0.0, 0.0, 0.0, 90.0, 0.01);
    const double cut = 0.002;
    double x[3] = {0.02, 0.0015, 0.0};   // 1.5 mm from face 1 (the x axis)
    EXPECT_NEAR(g.distanceToFace1(x), 0.0015, 1e-15);
    EXPECT_TRUE(g.nearFace1(x, cut));
    EXPECT_FALSE(g.nearFace2(x, cut));
    double y[3] = {0.0019, 0.02, 0.0};   // 1.9 mm from face 2 (the y axis)
    EXPECT_NEAR(g.distanceToFace2(y), 0.0019, 1e-15);
    EXPECT_TRUE(g.nearFace2(y, cut));
    EXPECT_FALSE(g.nearFace1(y, cut));
    // Beyond the axis (negative x) a point is not near face 1, whatever its distance to the plane.
    double z[3] = {-0.02, 0.0005, 0.0};
    EXPECT_FALSE(g.nearFace1(z, cut));
    // The sector is wide enough for this cutoff iff r_inner sin(angle/2) >= cut.
    EXPECT_NEAR(g.halfWidthAt(0.01), 0.01 * std::sin(M_PI / 4), 1e-15);
}

TEST(HistoryLayout, VectorsAmongScalars)
{
    // hertz + tangential history + willett + rolling epsd2, as the pair style names them.
    const std::vector<std::string> names = {"willettBridge", "shearx", "sheary", "shearz", "r_torquex_old",
                                            "r_torquey_old", "r_torquez_old"};
    EXPECT_EQ(Wetgran::vectorOffsets(names), (std::vector<int>{1, 4}));
    // Numbered components, and rolling luding's torsion triple registered as x, y, y.
    const std::vector<std::string> more = {"contflag", "elastic_force_normal_0", "elastic_force_normal_1",
                                           "elastic_force_normal_2", "r_tor_torquex_old", "r_tor_torquey_old",
                                           "r_tor_torquey_old"};
    EXPECT_EQ(Wetgran::vectorOffsets(more), (std::vector<int>{1, 4}));
    // Scalars only, and triples that are not components of one vector.
    EXPECT_TRUE(Wetgran::vectorOffsets({"linIrrBond"}).empty());
    EXPECT_TRUE(Wetgran::vectorOffsets({"deltaMax", "old_delta", "kc", "fo"}).empty());
    EXPECT_TRUE(Wetgran::vectorOffsets({"ax", "bx", "cx"}).empty());
}
