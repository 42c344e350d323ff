// Geometry of an angular periodic sector about an axis parallel to z: which face a grain has
// crossed, which grains lie within the ghost cutoff of a face, and the rotations that map one
// face onto the other. Free of LIGGGHTS, so it is unit-tested on its own.
//
// The sector spans the angles [start, start + angle) about (cx, cy), counter-clockwise seen from
// +z. Face 1 is the half-plane at `start`, face 2 the one at `start + angle`. A grain that leaves
// through face 2 re-enters through face 1 rotated by -angle, and the other way round.
#ifndef WETGRAN_SECTOR_GEOMETRY_H
#define WETGRAN_SECTOR_GEOMETRY_H

#include <cmath>

namespace Wetgran {

class SectorGeometry {
public:
    SectorGeometry(double cx, double cy, double startDeg, double angleDeg, double rInner)
        : cx_(cx), cy_(cy), startDeg_(startDeg), angleDeg_(angleDeg), rInner_(rInner)
    {
        const double toRad = M_PI / 180.0;
        const double start = startDeg * toRad, angle = angleDeg * toRad;
        angle_ = angle;
        cosStart_ = std::cos(start);
        sinStart_ = std::sin(start);
        cosAngle_ = std::cos(angle);
        sinAngle_ = std::sin(angle);
        // The complement of the sector is split at its middle: a grain past that line has crossed
        // face 1, one before it face 2 (grains cross by far less than a step of this size).
        splitAngle_ = angle + 0.5 * (2.0 * M_PI - angle);
    }

    double cx() const { return cx_; }
    double cy() const { return cy_; }
    double startDeg() const { return startDeg_; }
    double angleDeg() const { return angleDeg_; }
    double rInner() const { return rInner_; }

    // Smallest distance at radius r from the bisector to either face plane: a ghost cutoff
    // below it keeps every grain near one face at most, so each pair across the seam is found
    // through exactly one image (sector angles up to 180 degrees).
    double halfWidthAt(double r) const { return r * std::sin(0.5 * angle_); }

    // +1: the point has left through face 2 (map it with rotate(-1)); -1: through face 1 (map it
    // with rotate(+1)); 0: inside.
    int crossedFace(const double *x) const
    {
        double u, w;
        local(x, u, w);
        double phi = std::atan2(w, u);
        if (phi < 0.0) phi += 2.0 * M_PI;
        if (phi < angle_) return 0;
        return phi < splitAngle_ ? +1 : -1;
    }

    // Distances to the planes of face 1 and face 2, positive inside the sector; only meaningful
    // for points on the faces' side of the axis (checked by nearFace1/nearFace2).
    double distanceToFace1(const double *x) const
    {
        double u, w;
        local(x, u, w);
        return w;
    }
    double distanceToFace2(const double *x) const
    {
        double u, w;
        local(x, u, w);
        return u * sinAngle_ - w * cosAngle_;
    }

    // Grains within `cut` of face 1 are imaged beyond face 2 (rotate(+1)), and vice versa.
    bool nearFace1(const double *x, double cut) const
    {
        double u, w;
        local(x, u, w);
        return u > 0.0 && w < cut;
    }
    bool nearFace2(const double *x, double cut) const
    {
        double u, w;
        local(x, u, w);
        const double along = u * cosAngle_ + w * sinAngle_;
        return along > 0.0 && u * sinAngle_ - w * cosAngle_ < cut;
    }

    double radiusSquared(const double *x) const
    {
        const double dx = x[0] - cx_, dy = x[1] - cy_;
        return dx * dx + dy * dy;
    }

    // Rotation by sign * angle about the axis: of a point (about the centre) or of a vector.
    void rotatePoint(double *x, int sign) const
    {
        const double dx = x[0] - cx_, dy = x[1] - cy_;
        const double s = sign * sinAngle_;
        x[0] = cx_ + cosAngle_ * dx - s * dy;
        x[1] = cy_ + s * dx + cosAngle_ * dy;
    }
    void rotateVector(double *v, int sign) const
    {
        const double s = sign * sinAngle_;
        const double vx = v[0], vy = v[1];
        v[0] = cosAngle_ * vx - s * vy;
        v[1] = s * vx + cosAngle_ * vy;
    }

private:
    // Coordinates in the frame whose u axis lies along face 1.
    void local(const double *x, double &u, double &w) const
    {
        const double dx = x[0] - cx_, dy = x[1] - cy_;
        u = cosStart_ * dx + sinStart_ * dy;
        w = -sinStart_ * dx + cosStart_ * dy;
    }

    double cx_, cy_, startDeg_, angleDeg_, rInner_;
    double angle_, cosStart_, sinStart_, cosAngle_, sinAngle_, splitAngle_;
};

} // namespace Wetgran

#endif
