// Unit tests of the liquid migration rules (laws/liquid_migration.h) against hand-computed
// values: formation (all of both films up to the cap, in proportion; the minimal volume),
// rupture (half to each grain), and the end-of-step settling of one grain's account.
#include <gtest/gtest.h>

#include "laws/liquid_migration.h"

using namespace wetgran::laws;

TEST(LiquidMigrationFormation, BothFilmsGoToTheBridgeBelowTheCap)
{
    const BridgeOffer o = offerBridge(10e-12, 20e-12, 42e-12, 0.0);
    EXPECT_EQ(o.shareA, 10e-12);
    EXPECT_EQ(o.shareB, 20e-12);
    EXPECT_DOUBLE_EQ(o.volume(), 30e-12);
}

TEST(LiquidMigrationFormation, ACappedBridgeTakesFromEachFilmInProportion)
{
    // 40 + 20 nl offered, cap 42 nl: 42 * 40/60 = 28 and 42 * 20/60 = 14.
    const BridgeOffer o = offerBridge(40e-12, 20e-12, 42e-12, 0.0);
    EXPECT_NEAR(o.shareA, 28e-12, 1e-26);
    EXPECT_NEAR(o.shareB, 14e-12, 1e-26);
    EXPECT_NEAR(o.volume(), 42e-12, 1e-26);
}

TEST(LiquidMigrationFormation, OneDryFilmAndTheWall)
{
    const BridgeOffer o = offerBridge(0.0, 50e-12, 42e-12, 0.0);
    EXPECT_EQ(o.shareA, 0.0);
    EXPECT_NEAR(o.shareB, 42e-12, 1e-26);
    const BridgeOffer w = offerWallBridge(30e-12, 42e-12, 0.0);
    EXPECT_EQ(w.shareA, 30e-12);
    EXPECT_EQ(w.shareB, 0.0);
    const BridgeOffer capped = offerWallBridge(50e-12, 42e-12, 0.0);
    EXPECT_EQ(capped.shareA, 42e-12);
}

TEST(LiquidMigrationFormation, NoBridgeBelowTheMinimalVolumeOrWithoutLiquid)
{
    EXPECT_EQ(offerBridge(1e-12, 2e-12, 42e-12, 5e-12).volume(), 0.0);
    EXPECT_DOUBLE_EQ(offerBridge(2.5e-12, 2.5e-12, 42e-12, 5e-12).volume(), 5e-12);  // V_min forms
    EXPECT_EQ(offerBridge(0.0, 0.0, 42e-12, 0.0).volume(), 0.0);
    EXPECT_EQ(offerBridge(1e-12, 1e-12, 0.0, 0.0).volume(), 0.0);          // V_max = 0: dry pair
    EXPECT_EQ(offerWallBridge(4e-12, 42e-12, 5e-12).volume(), 0.0);
}

TEST(LiquidMigrationRupture, HalfToEachGrainWhateverEachGave)
{
    // A bridge of 42 nl made of 28 + 14: grain A gets 21 back (transfer -7 on top of its own
    // 28, which the settling returns), grain B 21 (transfer +7); the transfers cancel.
    EXPECT_NEAR(ruptureTransfer(42e-12, 28e-12), -7e-12, 1e-26);
    EXPECT_NEAR(ruptureTransfer(42e-12, 14e-12), 7e-12, 1e-26);
}

TEST(LiquidMigrationSettle, ARupturedBridgeReturnsItsLiquidToTheFilm)
{
    // Film 5, committed 28 (one bridge); the bridge ruptured: live 0, transfer -7 -> film 26.
    const GrainLiquid before = {5e-12, 28e-12, 1.0};
    const GrainStep step = {0.0, -7e-12, 0.0};
    const GrainLiquid after = settle(before, step);
    EXPECT_NEAR(after.film, 26e-12, 1e-26);
    EXPECT_EQ(after.committed, 0.0);
    EXPECT_EQ(after.scale, 1.0);
}

TEST(LiquidMigrationSettle, NewBridgesArePaidInFullWhenTheFilmSuffices)
{
    const GrainLiquid before = {30e-12, 10e-12, 1.0};
    const GrainStep step = {10e-12, 0.0, 12e-12};  // one live bridge, shares asked 12
    const GrainLiquid after = settle(before, step);
    EXPECT_NEAR(after.film, 18e-12, 1e-26);
    EXPECT_NEAR(after.committed, 22e-12, 1e-26);
    EXPECT_EQ(after.scale, 1.0);
}

TEST(LiquidMigrationSettle, BridgesAskingForMoreThanTheFilmShareItInProportion)
{
    // Two bridges formed in one step each asked for all of a 20 nl film: 40 asked, scale 1/2.
    const GrainLiquid before = {20e-12, 0.0, 1.0};
    const GrainStep step = {0.0, 0.0, 40e-12};
    const GrainLiquid after = settle(before, step);
    EXPECT_EQ(after.film, 0.0);
    EXPECT_NEAR(after.committed, 20e-12, 1e-26);
    EXPECT_DOUBLE_EQ(after.scale, 0.5);
}

TEST(LiquidMigrationSettle, ABridgeDroppedWithoutRuptureGivesItsShareBack)
{
    // Committed 14 to a bridge that is no longer live (no rupture seen): back to the film.
    const GrainLiquid before = {1e-12, 14e-12, 1.0};
    const GrainStep step = {0.0, 0.0, 0.0};
    const GrainLiquid after = settle(before, step);
    EXPECT_NEAR(after.film, 15e-12, 1e-26);
    EXPECT_EQ(after.committed, 0.0);
}

TEST(LiquidMigrationSettle, TwoGrainsConserveTheirLiquidThroughFormationAndRupture)
{
    // Grains A (40 nl) and B (20 nl) form a capped 42 nl bridge, then rupture it.
    GrainLiquid a = {40e-12, 0.0, 1.0}, b = {20e-12, 0.0, 1.0};
    const BridgeOffer o = offerBridge(a.film, b.film, 42e-12, 0.0);
    a = settle(a, GrainStep{0.0, 0.0, o.shareA});
    b = settle(b, GrainStep{0.0, 0.0, o.shareB});
    const double shareA = o.shareA * a.scale, shareB = o.shareB * b.scale;  // the next step
    a = settle(a, GrainStep{shareA, 0.0, 0.0});
    b = settle(b, GrainStep{shareB, 0.0, 0.0});
    EXPECT_NEAR(a.film + a.committed + b.film + b.committed, 60e-12, 1e-26);
    const double volume = shareA + shareB;
    a = settle(a, GrainStep{0.0, ruptureTransfer(volume, shareA), 0.0});
    b = settle(b, GrainStep{0.0, ruptureTransfer(volume, shareB), 0.0});
    EXPECT_NEAR(a.film, 40e-12 - 28e-12 + 21e-12, 1e-26);
    EXPECT_NEAR(b.film, 20e-12 - 14e-12 + 21e-12, 1e-26);
    EXPECT_NEAR(a.film + b.film, 60e-12, 1e-26);
}
