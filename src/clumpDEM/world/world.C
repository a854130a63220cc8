/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    world: set-up (materials, shapes, walls, blocks), checks, the stable
    step, advance() with its sub-steps (kick, drift), staged release,
    sleeping, energies.
\*---------------------------------------------------------------------------*/

#include "world.H"
#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace
{
    const double pi = 3.14159265358979323846;

    std::string str(const clumpDEM::vector& v)
    {
        std::ostringstream os;
        os.precision(8);
        os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
        return os.str();
    }
}


clumpDEM::world::world(const settings& s)
:
    settings_(s),
    warningHandler_([](const std::string& m){ std::cerr << "clumpDEM warning: " << m << '\n'; })
{
    settings_.validate();
    model_ = contactModel::New(settings_);
}


clumpDEM::world::~world() = default;


void clumpDEM::world::checkIndex(int b) const
{
    if (b < 0 || b >= nBlocks())
    {
        throw inputError("block index " + std::to_string(b) + " out of range");
    }
}


int clumpDEM::world::addMaterial(const material& m)
{
    m.validate();
    for (const material& o : materials_)
    {
        if (o.name == m.name)
        {
            throw inputError("material " + m.name + " given twice");
        }
    }
    materials_.push_back(m);
    updatePairs();
    return nMaterials() - 1;
}


int clumpDEM::world::addShape(const shape& s)
{
    if (s.nDim() != settings_.nDim || s.depth() != settings_.depth)
    {
        // Union properties are per dimension and depth: recompute them
        shapes_.push_back(shape(s.name(), s.elements(), settings_.nDim, settings_.depth));
    }
    else
    {
        shapes_.push_back(s);
    }
    return nShapes() - 1;
}


void clumpDEM::world::addWall(const wall& w)
{
    const double nn = w.normal.norm();
    if (!(nn > 0) || !w.point.allFinite() || !w.normal.allFinite())
    {
        throw inputError("wall " + w.name + ": normal " + str(w.normal) + " is not a valid direction");
    }
    // (mesh faces and their planes carry round-off out of the plane)
    if (settings_.nDim == 2 && std::abs(w.normal.z()) > 1e-6*nn)
    {
        throw inputError
        (
            "wall " + w.name + ": normal " + str(w.normal)
          + " has a z component in 2D"
        );
    }
    if (w.materialI >= nMaterials())
    {
        throw inputError("wall " + w.name + ": material index " + std::to_string(w.materialI) + " out of range");
    }
    wall wn = w;
    wn.normal /= nn;
    if (settings_.nDim == 2) wn.normal.z() = 0;
    const int wi = int(walls_.size());
    int group = wi, face = -1;
    if (!wn.polygon.empty())
    {
        for (const vector& p : wn.polygon)
        {
            if (!p.allFinite())
            {
                throw inputError("wall " + w.name + ": vertex " + str(p) + " is not finite");
            }
        }
        faces_.push_back(wallFace(wn, settings_.nDim));
        faceWall_.push_back(wi);
        face = int(faces_.size()) - 1;
        for (int k = 0; k < wi && !wn.surface.empty(); ++k)
        {
            if (wallFace_[k] >= 0 && walls_[k].surface == wn.surface)
            {
                group = wallGroup_[k];
                break;
            }
        }
        faceGridReach_ = -1;
    }
    walls_.push_back(wn);
    wallFace_.push_back(face);
    wallGroup_.push_back(group);
    rebuild_ = true;
    updatePairs();
}


void clumpDEM::world::addPeriodic(const periodicity& p)
{
    const double L = p.translation.norm();
    if (!(L > 0) || !p.origin.allFinite() || !p.translation.allFinite())
    {
        throw inputError("periodic direction: translation " + str(p.translation) + " is not a valid vector");
    }
    if (settings_.nDim == 2 && std::abs(p.translation.z()) > 1e-12*L)
    {
        throw inputError("periodic direction: translation " + str(p.translation) + " has a z component in 2D");
    }
    for (const periodicity& q : periodic_)
    {
        if (std::abs(q.translation.dot(p.translation)) > 1e-9*L*q.translation.norm())
        {
            throw inputError("periodic direction: translation " + str(p.translation) + " is not normal to " + str(q.translation));
        }
    }
    periodicity pn = p;
    if (settings_.nDim == 2) pn.translation.z() = 0;
    periodic_.push_back(pn);
    // Images: the sign combinations whose first non-zero sign is +
    const int n = int(periodic_.size());
    imageShifts_.clear();
    imageSigns_.clear();
    int total = 1;
    for (int k = 0; k < n; ++k) total *= 3;
    for (int code = 0; code < total; ++code)
    {
        std::vector<int> sg(n);
        int c = code, first = 0;
        vector shift = vector::Zero();
        for (int k = 0; k < n; ++k)
        {
            sg[k] = c % 3 - 1;
            c /= 3;
            shift += sg[k]*periodic_[k].translation;
        }
        for (int k = n - 1; k >= 0; --k)
        {
            if (sg[k] != 0) first = sg[k];
        }
        if (first > 0)
        {
            imageShifts_.push_back(shift);
            imageSigns_.push_back(sg);
        }
    }
    rebuild_ = true;
}


double clumpDEM::world::wallDistance(int w, const vector& p, double r) const
{
    const wall& wl = walls_[w];
    return wallFace_[w] >= 0
      ? faces_[wallFace_[w]].distance(p, r)
      : (p - wl.point).dot(wl.normal);
}


clumpDEM::vector clumpDEM::world::minimumImage(const vector& d) const
{
    vector r = d;
    for (const periodicity& p : periodic_)
    {
        const double s = r.dot(p.translation)/p.translation.squaredNorm();
        r -= std::round(s)*p.translation;
    }
    return r;
}


void clumpDEM::world::wrapPeriodic()
{
    for (block& k : blocks_)
    {
        for (const periodicity& p : periodic_)
        {
            const double s =
                (k.x - p.origin).dot(p.translation)/p.translation.squaredNorm();
            if (s >= 1 || s < 0)
            {
                k.x -= std::floor(s)*p.translation;
            }
        }
    }
}


double clumpDEM::world::damping
(
    const materialPair& p, const std::string& where
) const
{
    try
    {
        return model_->dampingFor(p.restitution);
    }
    catch (const inputError& e)
    {
        throw inputError(where + " (" + model_->type() + "): " + e.what());
    }
}


void clumpDEM::world::updatePairs()
{
    const int nm = nMaterials(), nw = int(walls_.size());
    const double sc = settings_.youngsModulusScale;
    pairs_.resize(nm*nm);
    for (int a = 0; a < nm; ++a)
    {
        for (int b = 0; b < nm; ++b)
        {
            materialPair p = materialPair::combine(materials_[a], materials_[b], sc);
            p.damping = damping(p, "materials " + materials_[a].name + " and " + materials_[b].name);
            pairs_[a*nm + b] = p;
        }
    }
    wallPairs_.resize(nm*nw);
    for (int a = 0; a < nm; ++a)
    {
        for (int w = 0; w < nw; ++w)
        {
            const int wm = walls_[w].materialI;
            materialPair p =
                wm < 0
              ? materialPair::rigidWall(materials_[a], sc)
              : materialPair::combine(materials_[a], materials_[wm], sc);
            p.damping = damping(p, "material " + materials_[a].name + " on wall " + walls_[w].name);
            wallPairs_[a*nw + w] = p;
        }
    }
    updateExtremes();
}


const clumpDEM::materialPair& clumpDEM::world::pairOf(int a, int b) const
{
    return pairs_[a*nMaterials() + b];
}


const clumpDEM::materialPair& clumpDEM::world::wallPairOf(int a, int w) const
{
    return wallPairs_[a*int(walls_.size()) + w];
}


int clumpDEM::world::addBlock
(
    int shapeI, int materialI, const vector& x, const quaternion& q,
    const vector& v, const vector& omega
)
{
    const std::string name = "block " + std::to_string(nBlocks());
    if (shapeI < 0 || shapeI >= nShapes())
    {
        throw inputError(name + ": shape index " + std::to_string(shapeI) + " out of range");
    }
    if (materialI < 0 || materialI >= nMaterials())
    {
        throw inputError(name + ": material index " + std::to_string(materialI) + " out of range");
    }
    if (!x.allFinite() || !v.allFinite() || !omega.allFinite() || !q.coeffs().allFinite() || q.norm() == 0)
    {
        throw inputError(name + ": non-finite position, velocity or orientation");
    }
    const bool twoD = settings_.nDim == 2;
    if (twoD)
    {
        if (q.x() != 0 || q.y() != 0)
        {
            throw inputError(name + ": orientation is not a rotation about z (2D)");
        }
        if (v.z() != 0 || omega.x() != 0 || omega.y() != 0)
        {
            throw inputError(name + ": velocity " + str(v) + " / angular velocity " + str(omega) + " leave the x-y plane (2D)");
        }
        if (nBlocks() > 0 && x.z() != blocks_[0].x.z())
        {
            throw inputError(name + ": z = " + std::to_string(x.z()) + " differs from block 0's mid-plane z (2D)");
        }
    }

    const shape& s = shapes_[shapeI];
    const material& m = materials_[materialI];
    block b;
    b.shapeI = shapeI;
    b.materialI = materialI;
    b.x = x;
    b.v = v;
    b.omega = omega;
    b.q = q.normalized();
    b.angle = twoD ? 2*std::atan2(b.q.z(), b.q.w()) : 0;
    if (twoD) b.q = quaternion(Eigen::AngleAxisd(b.angle, vector::UnitZ()));
    b.mass = m.density*s.volume();
    b.inertiaBody = m.density*s.inertiaPerDensity();
    blocks_.push_back(b);

    const int bi = nBlocks() - 1;
    blockStart_.resize(bi + 2);
    blockStart_[bi] = nElements();
    for (const element& e : s.elements())
    {
        elementBlock_.push_back(bi);
        elementRadius_.push_back(e.radius);
        elementOffset_.push_back(e.offset);
        elementPosition_.push_back(b.x + b.q.toRotationMatrix()*e.offset);
        maxRadius_ = std::max(maxRadius_, e.radius);
    }
    blockStart_[bi + 1] = nElements();

    rotation_.push_back(b.q.toRotationMatrix());
    if (twoD)
    {
        tensor inv = tensor::Zero();
        inv(2, 2) = 1/b.inertiaBody(2, 2);
        inverseInertiaBody_.push_back(inv);
    }
    else
    {
        inverseInertiaBody_.push_back(b.inertiaBody.inverse());
    }
    bodies_.push_back
    (
        body
        {
            b.x, b.v, b.omega, 1/b.mass,
            rotation_.back()*inverseInertiaBody_.back()*rotation_.back().transpose()
        }
    );

    // Smallest effective mass at a contact on this clump:
    // 1/(1/m + (r x n).I^-1 (r x n)) >= 1/(1/m + r^2/lambda_min(I))
    const double lambda =
        twoD
      ? b.inertiaBody(2, 2)
      : Eigen::SelfAdjointEigenSolver<tensor>(b.inertiaBody).eigenvalues()(0);
    const double r = s.boundingRadius();
    effectiveMass_.push_back(1/(1/b.mass + r*r/lambda));

    force_.push_back(vector::Zero());
    torque_.push_back(vector::Zero());
    contactImpulse_.push_back(vector::Zero());
    contactAngularImpulse_.push_back(vector::Zero());
    positionAfterAdvance_.push_back(b.x);
    orientationAfterAdvance_.push_back(b.q);
    // Keep the histories of the existing contacts over the next rebuild
    if (!historiesGathered_) gatherActive();
    historiesGathered_ = true;
    neighbours_.clear();
    rebuild_ = true;
    forcesValid_ = false;
    // Stable-step extremes: this block only (advance() redoes them all)
    maxMass_ = std::max(maxMass_, b.mass);
    minEffectiveMass_ = std::min(minEffectiveMass_, effectiveMass_.back());
    return bi;
}


void clumpDEM::world::updateExtremes()
{
    maxMass_ = 0;
    minEffectiveMass_ = std::numeric_limits<double>::infinity();
    for (int b = 0; b < nBlocks(); ++b)
    {
        if (blocks_[b].fixed) continue;
        maxMass_ = std::max(maxMass_, blocks_[b].mass);
        minEffectiveMass_ = std::min(minEffectiveMass_, effectiveMass_[b]);
    }
    maxEstarBlocks_ = 0;
    maxDampingRatioBlocks_ = 0;
    for (const materialPair& p : pairs_)
    {
        maxEstarBlocks_ = std::max(maxEstarBlocks_, p.Estar);
        maxDampingRatioBlocks_ = std::max(maxDampingRatioBlocks_, model_->dampingRatio(p.damping));
    }
    maxEstarWalls_ = 0;
    maxDampingRatioWalls_ = 0;
    for (const materialPair& p : wallPairs_)
    {
        maxEstarWalls_ = std::max(maxEstarWalls_, p.Estar);
        maxDampingRatioWalls_ = std::max(maxDampingRatioWalls_, model_->dampingRatio(p.damping));
    }
}


void clumpDEM::world::check() const
{
    const double tol = settings_.overlapTolerance;
    for (int i = 0; i < nElements(); ++i)
    {
        if (settings_.contactMargin >= elementRadius_[i])
        {
            const int b = elementBlock_[i];
            throw inputError
            (
                "settings: entry contactMargin = "
              + std::to_string(settings_.contactMargin)
              + " must be below the smallest element radius (block "
              + std::to_string(b) + " element "
              + std::to_string(i - blockStart_[b]) + ", radius "
              + std::to_string(elementRadius_[i]) + ")"
            );
        }
    }
    // Blocks against the periods: a block and its image must not meet
    for (const periodicity& p : periodic_)
    {
        const double L = p.translation.norm();
        for (int b = 0; b < nBlocks(); ++b)
        {
            double reach = 0;
            const vector& x = blocks_[b].x;
            for (int i = blockStart_[b]; i < blockStart_[b + 1]; ++i)
            {
                const int e = i - blockStart_[b];
                reach = std::max(reach, (elementCentre(b, e) - x).norm() + elementRadius_[i]);
            }
            if (4*reach + 2*settings_.neighbourSkin*maxRadius_ >= L)
            {
                throw inputError
                (
                    "block " + std::to_string(b) + " (reach "
                  + std::to_string(reach) + " from its centre) is too large"
                    " for the periodic length " + std::to_string(L)
                  + ": it must stay below a quarter of it"
                );
            }
        }
    }
    // Elements against walls
    for (int i = 0; i < nElements(); ++i)
    {
        const int b = elementBlock_[i];
        const vector p = elementCentre(b, i - blockStart_[b]);
        for (int wi = 0; wi < int(walls_.size()); ++wi)
        {
            const wall& w = walls_[wi];
            // A face: the distance to its closest point (an element far
            // behind its plane is on the other side of a non-convex
            // surface, not in contact)
            const double d = wallDistance(wi, p, elementRadius_[i]);
            if (d > 1e299) continue;
            if (d < 0 || elementRadius_[i] - d > tol*elementRadius_[i])
            {
                throw inputError
                (
                    "block " + std::to_string(b) + " element "
                  + std::to_string(i - blockStart_[b]) + " (centre " + str(p)
                  + ", radius " + std::to_string(elementRadius_[i])
                  + ") is outside wall " + w.name + " (distance "
                  + std::to_string(d)
                  + (wallFace_[wi] >= 0 ? " from the face)" : " from the plane)")
                );
            }
        }
    }
    // Elements of different blocks (cell list, O(N))
    std::vector<vector> pts(nElements());
    for (int i = 0; i < nElements(); ++i)
    {
        const int b = elementBlock_[i];
        pts[i] = elementCentre(b, i - blockStart_[b]);
    }
    cellList cl;
    cl.build(pts, 2*maxRadius_, settings_.nDim);
    const int nz = settings_.nDim == 3 ? 1 : 0;
    for (int i = 0; i < nElements(); ++i)
    {
        int ci, cj, ck;
        cl.ijk(cl.cellOf(i), ci, cj, ck);
        for (int dk = -nz; dk <= nz; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
            const int a = ci + di, bb = cj + dj, c = ck + dk;
            if (a < 0 || bb < 0 || c < 0 || a >= cl.nx() || bb >= cl.ny() || c >= cl.nz()) continue;
            const int cell = cl.index(a, bb, c);
            for (int k = cl.start(cell); k < cl.start(cell + 1); ++k)
            {
                const int j = cl.items()[k];
                if (j <= i || elementBlock_[j] == elementBlock_[i]) continue;
                const double dist = (pts[j] - pts[i]).norm();
                const double delta = elementRadius_[i] + elementRadius_[j] - dist;
                if (delta > tol*std::min(elementRadius_[i], elementRadius_[j]))
                {
                    const int bi = elementBlock_[i], bj = elementBlock_[j];
                    throw inputError
                    (
                        "blocks " + std::to_string(bi) + " and "
                      + std::to_string(bj) + " overlap at the start: element "
                      + std::to_string(i - blockStart_[bi]) + " of block "
                      + std::to_string(bi) + " and element "
                      + std::to_string(j - blockStart_[bj]) + " of block "
                      + std::to_string(bj) + " by " + std::to_string(delta)
                      + " (allowed " + std::to_string(tol) + " x radius)"
                    );
                }
            }
        }
    }
}


clumpDEM::vector clumpDEM::world::elementCentre(int b, int e) const
{
    const block& k = blocks_[b];
    return k.x + k.q.toRotationMatrix()*elementOffset_[blockStart_[b] + e];
}


clumpDEM::vector clumpDEM::world::velocityAt(int b, const vector& p) const
{
    const block& k = blocks_[b];
    const vector r = periodic_.empty() ? vector(p - k.x) : minimumImage(p - k.x);
    return k.v + k.omega.cross(r);
}


void clumpDEM::world::setExternal(int b, const vector& F, const vector& T)
{
    checkIndex(b);
    blocks_[b].fExt = F;
    blocks_[b].tExt = T;
    if (settings_.nDim == 2)
    {
        blocks_[b].fExt.z() = 0;
        blocks_[b].tExt.x() = 0;
        blocks_[b].tExt.y() = 0;
    }
}


void clumpDEM::world::addVelocity(int b, const vector& dv, const vector& dw)
{
    checkIndex(b);
    block& B = blocks_[b];
    if (B.fixed || B.asleep)
    {
        return;
    }
    B.v += dv;
    B.omega += dw;
    if (settings_.nDim == 2)
    {
        B.v.z() = 0;
        B.omega.x() = 0;
        B.omega.y() = 0;
    }
}


double clumpDEM::world::massStar(int bi, int bj) const
{
    const double mi = blocks_[bi].mass;
    if (bj < 0 || blocks_[bj].fixed) return mi;
    const double mj = blocks_[bj].mass;
    if (blocks_[bi].fixed) return mj;
    return mi*mj/(mi + mj);
}


double clumpDEM::world::stableStep() const
{
    if (maxMass_ <= 0 || (walls_.empty() && nBlocks() < 2))
    {
        return std::numeric_limits<double>::infinity();
    }
    double vMax = 0;
    for (int b = 0; b < nBlocks(); ++b)
    {
        const block& k = blocks_[b];
        if (k.fixed) continue;
        vMax = std::max(vMax, k.v.norm() + k.omega.norm()*shapes_[k.shapeI].boundingRadius());
    }
    const double v = std::max(settings_.referenceVelocity, 2*vMax);

    // Stiffest spring (largest R*, m* in the Hertz matching, E*) against the
    // smallest effective mass: omega0 = sqrt(k/m_eff).  The step is
    // stepFraction of the contact time pi/omega0, and at most half the
    // velocity Verlet limit of the damped spring, 2 (sqrt(1 + z^2) - z)/omega0,
    // z the damping ratio (the dashpot is sized with the contact's own
    // effective mass, so z = zeta)
    double hMin = std::numeric_limits<double>::infinity();
    auto limit = [&](double k, double mEff, double z)
    {
        const double w0 = std::sqrt(k/mEff);
        hMin = std::min(hMin, settings_.stepFraction*pi/w0);
        hMin = std::min(hMin, (std::sqrt(1 + z*z) - z)/w0);
    };
    materialPair mp{};
    if (nBlocks() > 1 && maxEstarBlocks_ > 0)
    {
        mp.Estar = maxEstarBlocks_;
        limit(model_->maxStiffness(mp, 0.5*maxRadius_, 0.5*maxMass_, v), 0.5*minEffectiveMass_, maxDampingRatioBlocks_);
    }
    if (!walls_.empty() && maxEstarWalls_ > 0)
    {
        mp.Estar = maxEstarWalls_;
        limit(model_->maxStiffness(mp, maxRadius_, maxMass_, v), minEffectiveMass_, maxDampingRatioWalls_);
    }
    // The film force is a dashpot c(s) <= c(roughness) of the largest R*
    // (an element on a wall): explicit stability needs h < 2 m_eff/c
    if (lubrication_.on())
    {
        const double c = lubrication_.coefficient(maxRadius_, 0);
        if (c > 0) hMin = std::min(hMin, minEffectiveMass_/c);
    }
    return hMin;
}


clumpDEM::tensor clumpDEM::world::invInertiaWorld
(
    int b, const quaternion& q
) const
{
    const tensor R = q.toRotationMatrix();
    return R*inverseInertiaBody_[b]*R.transpose();
}


void clumpDEM::world::syncOrientation()
{
    // Positions/orientations changed through blockAt(): follow them
    bool changed = false;
    for (int b = 0; b < nBlocks(); ++b)
    {
        block& k = blocks_[b];
        if (k.x != positionAfterAdvance_[b] || !(k.q.coeffs() == orientationAfterAdvance_[b].coeffs()))
        {
            changed = true;
            if (settings_.nDim == 2)
            {
                k.q.normalize();
                k.angle = 2*std::atan2(k.q.z(), k.q.w());
                k.q = quaternion(Eigen::AngleAxisd(k.angle, vector::UnitZ()));
            }
            else
            {
                k.q.normalize();
            }
            positionAfterAdvance_[b] = k.x;
            orientationAfterAdvance_[b] = k.q;
        }
    }
    if (changed) forcesValid_ = false;
}


void clumpDEM::world::advance(double dt)
{
    if (!(dt > 0))
    {
        if (dt == 0) return;
        throw inputError("advance: time step " + std::to_string(dt) + " must be > 0");
    }
    releaseDue();
    syncOrientation();
    updateExtremes();

    const double hStable = stableStep();
    double h0 = hStable;
    if (settings_.fixedStep > 0)
    {
        h0 = settings_.fixedStep;
        if (h0 > hStable && !warnedFixedStep_)
        {
            warnedFixedStep_ = true;
            std::ostringstream os;
            os << "fixedStep " << h0 << " exceeds the stable step " << hStable
               << " (stepFraction " << settings_.stepFraction
               << " of the shortest contact time); the contacts may be inaccurate or unstable";
            warningHandler_(os.str());
        }
    }
    long long n = std::isfinite(h0) ? static_cast<long long>(std::ceil(dt/h0*(1 - 1e-12))) : 1;
    if (n < 1) n = 1;
    const double h = dt/n;

    for (int b = 0; b < nBlocks(); ++b)
    {
        contactImpulse_[b].setZero();
        contactAngularImpulse_[b].setZero();
    }
    // A fresh neighbour list at every advance(): the state at this point
    // decides everything that follows (restarts continue bit-identically)
    rebuild_ = true;
    if (!forcesValid_)
    {
        computeForces(0);
        forcesValid_ = true;
    }
    for (long long s = 0; s < n; ++s) subStep(h);

    for (int b = 0; b < nBlocks(); ++b)
    {
        blocks_[b].fContact = contactImpulse_[b]/dt;
        blocks_[b].tContact = contactAngularImpulse_[b]/dt;
        positionAfterAdvance_[b] = blocks_[b].x;
        orientationAfterAdvance_[b] = blocks_[b].q;
    }
    time_ += dt;
    lastSubSteps_ = int(n);
    updateSleep();
    if (!periodic_.empty())
    {
        wrapPeriodic();
        for (int b = 0; b < nBlocks(); ++b)
        {
            positionAfterAdvance_[b] = blocks_[b].x;
        }
    }
}


void clumpDEM::world::holdUntil(int b, double t)
{
    checkIndex(b);
    if (!std::isfinite(t) || t < 0)
    {
        throw inputError
        (
            "block " + std::to_string(b) + ": release time "
          + std::to_string(t) + " must be >= 0"
        );
    }
    block& k = blocks_[b];
    k.releaseTime = t;
    if (t > time_)
    {
        k.fixed = true;
        k.v.setZero();
        k.omega.setZero();
    }
    else
    {
        k.fixed = false;
    }
    forcesValid_ = false;
}


void clumpDEM::world::releaseDue()
{
    // Due when the time has reached releaseTime to round-off of the sum of
    // the steps that led to it
    const double tol = 1e-12*std::max(1.0, std::abs(time_));
    for (block& k : blocks_)
    {
        if (k.held() && time_ >= k.releaseTime - tol)
        {
            k.fixed = false;
            k.asleep = false;
            k.calm = 0;
            k.v.setZero();
            k.omega.setZero();
            forcesValid_ = false;
        }
    }
}


int clumpDEM::world::nHeld() const
{
    int n = 0;
    for (const block& k : blocks_)
    {
        if (k.held()) ++n;
    }
    return n;
}


void clumpDEM::world::updateSleep()
{
    const double vs = settings_.sleepVelocity;
    const double g = settings_.gravity.norm();
    if (!(vs > 0) || !(g > 0)) return;

    for (int b = 0; b < nBlocks(); ++b)
    {
        block& k = blocks_[b];
        if (k.fixed) continue;
        const double W = settings_.wakeForce*k.mass*g;
        const double R = shapes_[k.shapeI].boundingRadius();
        const vector F = k.fContact + k.fExt + k.mass*settings_.gravity;
        const vector T = k.tContact + k.tExt;
        const bool balanced = F.norm() < W && T.norm() < W*R;
        if (k.asleep)
        {
            if (!balanced)
            {
                k.asleep = false;
                k.calm = 0;
                ++nWakes_;
            }
            continue;
        }
        const bool slow = k.v.norm() < vs && k.omega.norm()*R < vs;
        k.calm = slow && balanced ? k.calm + 1 : 0;
        if (k.calm >= settings_.sleepSteps)
        {
            k.asleep = true;
            k.v.setZero();
            k.omega.setZero();
        }
    }
}


int clumpDEM::world::nAsleep() const
{
    int n = 0;
    for (const block& k : blocks_) n += k.asleep;
    return n;
}


void clumpDEM::world::kick(int b, double hh)
{
    // Half-step impulse of the forces at the current positions
    block& k = blocks_[b];
    contactImpulse_[b] += hh*force_[b];
    contactAngularImpulse_[b] += hh*torque_[b];
    if (k.fixed || k.asleep) return;
    const vector F = force_[b] + k.fExt + k.mass*settings_.gravity;
    const vector T = torque_[b] + k.tExt;
    k.v += (hh/k.mass)*F;
    if (settings_.nDim == 2)
    {
        k.v.z() = 0;
        k.omega.z() += hh*T.z()/k.inertiaBody(2, 2);
    }
    else
    {
        const tensor& R = rotation_[b];
        const vector L = R*(k.inertiaBody*(R.transpose()*k.omega)) + hh*T;
        k.omega = R*(inverseInertiaBody_[b]*(R.transpose()*L));
    }
}


void clumpDEM::world::drift(int b, double h)
{
    // Free motion over h: translation, and rotation with the angular
    // momentum L held (3D: midpoint rotation, omega = I_w(q)^-1 L)
    block& k = blocks_[b];
    if (k.fixed || k.asleep) return;
    k.x += h*k.v;
    if (settings_.nDim == 2)
    {
        k.angle += h*k.omega.z();
        k.q = quaternion(Eigen::AngleAxisd(k.angle, vector::UnitZ()));
    }
    else
    {
        const tensor& R = rotation_[b];
        const vector L = R*(k.inertiaBody*(R.transpose()*k.omega));
        const double a0 = 0.5*h*k.omega.norm();
        const quaternion qHalf =
            a0 > 0
          ? quaternion(Eigen::AngleAxisd(a0, k.omega.normalized()))*k.q
          : k.q;
        const vector wHalf = invInertiaWorld(b, qHalf.normalized())*L;
        const double a1 = wHalf.norm()*h;
        if (a1 > 0)
        {
            k.q =
                (
                    quaternion(Eigen::AngleAxisd(a1, wHalf.normalized()))*k.q
                ).normalized();
        }
        // invInertiaWorld(b, k.q), with its rotation matrix kept
        const tensor R1 = k.q.toRotationMatrix();
        tensor& invI = bodies_[b].inverseInertia;
        invI = R1*inverseInertiaBody_[b]*R1.transpose();
        k.omega = invI*L;
        rotation_[b] = R1;
        return;
    }
    // (R I^-1 R^T stays I^-1: a rotation about z, I^-1 only zz)
    rotation_[b] = k.q.toRotationMatrix();
}


void clumpDEM::world::subStep(double h)
{
    for (int b = 0; b < nBlocks(); ++b)
    {
        kick(b, 0.5*h);
        drift(b, h);
    }
    computeForces(h);
    ++nSubSteps_;
    for (int b = 0; b < nBlocks(); ++b) kick(b, 0.5*h);
}


double clumpDEM::world::kineticEnergy() const
{
    double E = 0;
    for (const block& k : blocks_)
    {
        const tensor R = k.q.toRotationMatrix();
        E += 0.5*k.mass*k.v.squaredNorm()
           + 0.5*k.omega.dot(R*(k.inertiaBody*(R.transpose()*k.omega)));
    }
    return E;
}


double clumpDEM::world::potentialEnergy() const
{
    double E = 0;
    for (const block& k : blocks_) E -= k.mass*settings_.gravity.dot(k.x);
    return E;
}


double clumpDEM::world::elasticEnergy() const
{
    double E = 0;
    for (const contact& c : contacts()) E += model_->energy(c.c, c.delta, c.xi);
    return E;
}
