/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The DEM world: rigid blocks (clumps of discs/spheres), walls (infinite
    planes, and the planar faces of curved or non-convex surfaces: wallFace),
    periodic directions, a run-time selected contact law, and the time
    integration.

    Each block moves as ONE rigid body (sum of its elements' contact forces,
    torques about its centre of mass).  This is the Passively Moving Solid
    rigidity projection (paper eq. 12-15, mass weighted) done exactly: the
    elements never leave their rigid positions, so the block's momenta are
    those the projection would keep, and it stays rigid to round-off.

    Integrator (per sub-step h, velocity Verlet, symplectic):
        v += h/2 F/m,  L = I_w omega + h/2 T         (kick)
        x += h v;  rotation over h with L fixed       (drift)
        contacts -> F, T at the new positions
        v += h/2 F/m,  omega = I_w^-1 (I_w omega + h/2 T)   (kick)
    F = contact + fExt + m g, T = contact + tExt.  3D drift: q rotated by
    omega(q_mid) h, q_mid = q rotated by omega(q) h/2, omega(q) = I_w(q)^-1 L,
    I_w = R I_body R^T; with L held this is the free rigid body's motion
    (the gyroscopic term of the body-frame Euler equations) to second order.
    2D: angle theta += h omega_z, q = rotation about z by theta; z velocity,
    x/y angular velocity and forces out of the plane are exactly zero.

    advance(dt) takes n = ceil(dt/h0) equal sub-steps (h0 = stableStep() or
    settings.fixedStep) with fExt/tExt held; fContact/tContact are the mean
    contact force/torque over them (impulse/dt: the velocity change they
    gave is dt fContact/m exactly).

    Stable step: the smaller of stepFraction * pi sqrt(m_eff/k_max) and half
    the velocity Verlet limit of the damped spring, 2 (sqrt(1 + z^2) - z)
    sqrt(m_eff/k_max) (z: the largest damping ratio), where k_max is the
    stiffest normal stiffness the law gives for the smallest element radius,
    the stiffest material pair and impact speed max(referenceVelocity,
    2 max block speed + omega r), and m_eff is the smallest effective mass at
    a contact on a clump, 1/(1/m + (r x n).I^-1 (r x n)) bounded below by
    1/(1/m + r^2/lambda_min(I)) with r = boundingRadius (halved for two
    blocks), and with the film force (setLubrication) at most m_eff/c_max,
    c_max its coefficient at the roughness.  settings.fixedStep above it gives
    a warning (once).

    Contact coefficients: each contact's law is sized (stiffness matching
    and dashpot) with the effective mass of the pair at the contact point
    where it starts, 1/m* = sum of 1/m + (r x n).I^-1 (r x n) over its free
    blocks (massAt), kept until the contact ends (and in the state), so that
    a clump rebounds with the material's restitution wherever it strikes.

    Staged release: a block with releaseTime > 0 is fixed (held at rest where
    it is, as in a barge's hold) until the world's time reaches releaseTime;
    the advance() that starts at or after it frees the block (fixed = false,
    from rest) and integrates it from there.  A released block is one with
    releaseTime > 0 and fixed false, so the state (which holds fixed and the
    time) restarts it as it was.

    Contacts: element-element of different blocks (not two fixed blocks),
    element-wall.  Wall faces (evaluateFaces): per element every contact
    inside a face, and a contact on an edge or vertex only where no face the
    element touches inside holds its point; a contact moving onto another
    face of the same surface keeps its history.  Periodic directions
    (addPeriodic): blocks leaving through a plane come back through the
    other (after each advance), and the neighbour search adds images of the
    elements near a plane (half of the sign combinations, so each pair
    across it is found once; the pair keeps the image's shift).
    Neighbour list (Verlet list) of the pairs closer than the
    sum of the radii + skin (settings.neighbourSkin x largest radius), built
    O(N) with a cell list and rebuilt when an element has moved more than
    half the skin, and at the start of every advance() (so that the state
    alone decides what follows: restarts continue bit-identically).  Each
    list entry carries its contact: the tangential spring per contact, keyed
    by (element, element) or (element, wall), lives while the contact lasts,
    is dropped when it ends, is rotated into the current tangent plane each
    sub-step, and is handed over by key when the list is rebuilt.

Usage
    clumpDEM::settings s;  s.nDim = 2;  s.depth = 0.1;
    clumpDEM::world w(s);
    int m = w.addMaterial({"concrete", 2300, 3e10, 0.2, 0.5, 0.5});
    int k = w.addShape(clumpDEM::shape::named("square2x2", 0.01, 0, 0, "sq", 2, 0.1));
    w.addWall({"bottom", vector(0,0,0), vector(0,1,0)});
    int b = w.addBlock(k, m, x, q, v, omega);
    w.check();                       // throws inputError on overlaps etc.
    w.setExternal(b, F, T);  w.advance(dt);
    w.blockAt(b).fContact ...
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMWorld_H
#define clumpDEMWorld_H

#include "clumpDEMTypes.H"
#include "settings.H"
#include "material.H"
#include "shape.H"
#include "contactModel.H"
#include "cellList.H"
#include "lubrication.H"
#include "wallFace.H"
#include <functional>
#include <iosfwd>
#include <memory>
#include <vector>

namespace clumpDEM
{

class world
{
public:

    //- Public state of one rigid clump
    struct block
    {
        int shapeI, materialI;
        vector x, v, omega;         // centre of mass, velocity, ang. velocity
        quaternion q;               // body -> world
        double angle = 0;           // 2D: rotation about z (q follows it)
        double mass;
        tensor inertiaBody;         // about the centre of mass, body frame
        vector fExt = vector::Zero(), tExt = vector::Zero(); // held over advance()
        vector fContact = vector::Zero(), tContact = vector::Zero(); // mean of the
                                    // last advance() (torque about x)
        bool fixed = false;         // does not move (keep v, omega zero)
        double releaseTime = 0;     // > 0: held (fixed, at rest) until the
                                    // world's time reaches it, then free
        //- Still waiting for its releaseTime (released blocks are not fixed)
        bool held() const { return fixed && releaseTime > 0; }
        bool asleep = false;        // at rest with balanced forces: not moved
                                    // until they stop balancing (settings)
        int calm = 0;               // consecutive calm advances (sleeping)
    };

    //- A periodic direction: a block that leaves through the plane at
    //  origin + translation comes back through the one at origin (and the
    //  other way), contacts act across it (translational only)
    struct periodicity
    {
        vector origin;              // a point of the first plane
        vector translation;         // from the first plane to the second
    };

    //- One contact of owner element i with element j (j >= 0) or wall -1 - j;
    //  xi is the spring of i relative to j
    struct contact
    {
        int j;
        vector xi;                  // tangential spring (history)
        double delta;               // overlap at the last evaluation
        double mass;                // effective mass at the contact point
                                    // at its start (massAt)
        contactCoeffs c;
    };

private:

    settings settings_;
    std::unique_ptr<contactModel> model_;
    std::vector<material> materials_;
    std::vector<shape> shapes_;
    std::vector<wall> walls_;
    //- Per wall: its face (index into faces_) or -1 (an infinite plane),
    //  and its group: the first wall of its surface (contacts with the
    //  faces of one surface are grouped as with one body)
    std::vector<int> wallFace_, wallGroup_;
    std::vector<wallFace> faces_;
    std::vector<int> faceWall_;              // per face: its wall

    // Periodic directions; the shifts of the images that the neighbour
    // search adds (half of the combinations of +-translation: each pair
    // across a periodic plane is found once)
    std::vector<periodicity> periodic_;
    std::vector<vector> imageShifts_;
    std::vector<std::vector<int>> imageSigns_;
    //- After an advance: blocks that left through a periodic plane come
    //  back through the other
    void wrapPeriodic();
    std::vector<block> blocks_;
    std::vector<materialPair> pairs_;      // nMat x nMat
    std::vector<materialPair> wallPairs_;  // nMat x (nWalls)

    // Elements of all blocks (flat arrays, block b's are
    // blockStart_[b] .. blockStart_[b + 1] - 1)
    std::vector<int> elementBlock_, blockStart_;
    std::vector<double> elementRadius_;
    std::vector<vector> elementOffset_;      // in the block frame
    std::vector<vector> elementPosition_;    // world frame, this sub-step
    double maxRadius_ = 0;                   // largest element radius

    // Per block
    std::vector<tensor> rotation_;           // of q (body -> world)
    std::vector<tensor> inverseInertiaBody_;
    //- What the contact loop reads of a block, in one place: x, v, omega
    //  and 1/m (0: fixed), copied at each evaluation, and R I^-1 R^T (R of
    //  rotation_, kept with it)
    struct body
    {
        vector x, v, omega;
        double inverseMass;
        tensor inverseInertia;
    };
    std::vector<body> bodies_;
    //- Lower bound of the effective mass at a contact on the block,
    //  1/(1/m + r^2/lambda_min(I)), r the bounding radius
    std::vector<double> effectiveMass_;
    std::vector<vector> force_, torque_;     // contacts, this sub-step
    //- Sums of h/2 (force, torque) over the kicks of an advance()
    std::vector<vector> contactImpulse_, contactAngularImpulse_;
    //- x and q after the last advance() (user changes force a rebuild)
    std::vector<vector> positionAfterAdvance_;
    std::vector<quaternion> orientationAfterAdvance_;
    bool forcesValid_ = false;

    // Extremes for the stable step (updated by addBlock/addMaterial/addWall)
    double maxMass_ = 0;
    double minEffectiveMass_ = 1e300;
    double maxEstarBlocks_ = 0, maxEstarWalls_ = 0;
    double maxDampingRatioBlocks_ = 0, maxDampingRatioWalls_ = 0;
    void updateExtremes();

    //- Neighbour-list entry: a pair (or element-wall) within the skin at
    //  the last build; carries the contact (history) while it lasts
    struct neighbour
    {
        int i, j;                   // elements; j < 0: wall -1 - j
        int blockI, blockJ;         // their blocks; blockJ = -1 for walls
        double reachI;              // centre of i to its contact surface:
                                    // radius + margin (wall), + margin/2
        double contactDistance;     // centre distance at which the contact
                                    // starts: ri + rj + margin (wall: reachI)
        bool active;                // in contact at the last evaluation
        contact c;
        // Wall faces (evaluateFaces): the overlap of a contact taken (<= 0:
        // a gap), -1e300: not taken (its point is that of another face)
        double faceDelta;
        // Periodic: j is seen at its position + shift (a periodic image);
        // for a wall face, the element i's image at its position + shift
        // meets the face
        vector shift;
        // This evaluation (active only): normal (i to j), contact point
        vector n, p;
        // The pair group (contactGroups_) of its two bodies and the
        // group's last entry in the list, from the build
        int group, groupLast;
    };
    std::vector<neighbour> neighbours_;

    //- The film force below the flow mesh's resolution (off until
    //  setLubrication)
    lubrication lubrication_;
    long long nLubricated_ = 0;

    //- Neighbour-list skin: neighbourSkin x largest radius, at least the
    //  lubrication range
    double skin() const;

    //- The pairs of bodies of the neighbour list (blocks lo < hi, or block
    //  lo and wall -1 - hi), found when it is built; their active contacts
    //  this evaluation: their number, summed normal stiffness coefficient
    //  kn, kn-weighted contact points and normals (oriented from lo), and
    //  the dashpot mass per unit kn (0: not shared, each contact keeps its
    //  own)
    struct contactGroup
    {
        int lo, hi, n;
        double K;
        vector kp, kNormal;         // points as seen from lo
        double massPerK;
        vector shiftHi;             // hi seen from lo at its position + it
        int last;                   // the list's last entry of the pair
        unsigned stamp;             // the evaluation its sums are of
    };
    //- The evaluation (computeForcesWith) count, for contactGroup::stamp
    unsigned groupStamp_ = 0;
    std::vector<contactGroup> contactGroups_;
    //- Per block: its groups (as lo), while the list is built
    std::vector<std::vector<int>> blockGroups_;
    //- Indices of the active neighbours this evaluation
    std::vector<int> activeNeighbours_;
    std::vector<vector> elementPositionAtBuild_;
    bool rebuild_ = true;
    int nActiveContacts_ = 0;

    // Active contacts by owner element, the source of the histories when
    // the list is rebuilt: histories_[historyBegin_[i] .. historyEnd_[i] - 1]
    std::vector<int> historyBegin_, historyEnd_;
    std::vector<contact> histories_;
    bool historiesGathered_ = false;   // histories_ holds the histories

    // Element data in cell order (streamed by the neighbour search)
    std::vector<vector> sortedPosition_;
    std::vector<double> sortedRadius_;
    std::vector<int> sortedBlock_;
    // The neighbour search's points: the elements, then their periodic
    // images (element, shift)
    std::vector<vector> searchPosition_;
    std::vector<int> imageElement_;
    std::vector<vector> imageShift_;

    void gatherActive();
    void buildNeighbours();

    // The wall faces binned into a uniform grid of cells of at least the
    // reach of an element (largest radius + margin + skin): an element
    // finds the faces near it in its own cell
    double faceGridReach_ = -1;
    vector faceGridOrigin_ = vector::Zero();
    double faceGridCell_ = 1;
    int faceGridN_[3] = {1, 1, 1};
    std::vector<int> faceGridStart_, faceGridItems_;
    void buildFaceGrid(double reach);
    //- Faces near point p (their grid cell), empty if none
    void facesNear(const vector& p, const int*& begin, const int*& end) const;
    //- The shifts of p's images near the faces: zero, and the periodic
    //  translations across the planes p is within reach of
    void faceShifts
    (
        const vector& p, double reach, std::vector<vector>& shifts
    ) const;

    //- The contacts of each element with the wall faces near it (header of
    //  wallFace): overlap, normal (faceDelta, n) of every face-wall
    //  neighbour; a contact that ends on one face of a surface while one
    //  starts on another hands its history over
    void evaluateFaces();

    cellList cells_;

    double time_ = 0;
    int lastSubSteps_ = 0;
    long long nContactEvaluations_ = 0;
    long long nSubSteps_ = 0;
    std::function<void(const std::string&)> warningHandler_;
    mutable bool warnedFixedStep_ = false;

    void checkIndex(int b) const;
    void updatePairs();
    double damping(const materialPair& p, const std::string& where) const;
    void updateElements();
    double rStar(double r1, double r2) const { return r1*r2/(r1 + r2); }
    double massStar(int bi, int bj) const;

    //- Effective mass of the pair (blocks bi, bj; bj < 0 a wall) at the
    //  contact point p with normal n: 1/m* = sum over the free blocks of
    //  1/m + (r x n).I^-1 (r x n), r = p - x (a fixed block adds nothing);
    //  from bodies_ (the contact loop's copy of the blocks)
    double massAt
    (
        int bi, int bj, const vector& n, const vector& p,
        const vector& shiftJ = vector::Zero()
    ) const;
    //- Contacts and their forces at the current positions; h: the step
    //  the tangential springs advance by (0: evaluate only)
    void computeForces(double h);

    //- The same for a known law type (inlined force calls); run by
    //  contactModelKernel<Law>::computeForces (worldContactsTemplates.C)
    template<class Law>
    void computeForcesWith(const Law& law, double h);

    //- The laws' kernels run computeForcesWith for their own type
    template<class Law>
    friend class contactModelKernel;

    //- (p - shiftJ: the contact point seen from block j's own position)
    template<class Law>
    void contactForce
    (
        const Law& law, int bi, int bj, const vector& n, const vector& p,
        const contactCoeffs& cc, contact& c, double h, const vector& shiftJ
    );

    //- Film force (lubrication_) of neighbour e out of contact: normal n
    //  (i to j), centre pi and radius ri of element i, surface gap, R*
    inline void lubricationForce
    (
        const neighbour& e, const vector& n, const vector& pi, double ri,
        double gap, double Rstar
    );

    //- Group index of the pair of neighbour e (made if new; list build)
    int groupOf(const neighbour& e);
    contactCoeffs coeffsFor(int i, int j, double mstar) const;
    bool carried(int i, int j, contact& c) const;
    void subStep(double h);
    void kick(int b, double hh);
    void drift(int b, double h);
    void syncOrientation();
    //- Before an advance: free the held blocks whose releaseTime has come
    void releaseDue();
    //- After an advance: put calm blocks to sleep, wake the unbalanced ones
    void updateSleep();
    long long nWakes_ = 0;
    tensor invInertiaWorld(int b, const quaternion& q) const;

public:

    explicit world(const settings&);
    ~world();

    int addMaterial(const material&);
    int addShape(const shape&);
    void addWall(const wall&);
    //- A periodic direction (throws inputError for a zero translation, one
    //  out of the plane in 2D, or one not normal to those given before)
    void addPeriodic(const periodicity&);
    const std::vector<periodicity>& periodic() const { return periodic_; }
    //- d less the periodic translations that bring it nearest to zero
    vector minimumImage(const vector& d) const;
    //- Distance of p from wall w: from the plane, or from a face
    //  (wallFace::distance: 1e300 where an element of radius r at p cannot
    //  touch it)
    double wallDistance(int w, const vector& p, double r) const;
    int addBlock
    (
        int shapeI, int materialI, const vector& x, const quaternion& q,
        const vector& v, const vector& omega
    );

    //- Throws inputError naming both blocks/elements (initial overlap beyond
    //  overlapTolerance x smaller radius) or block/element/wall (element
    //  outside a wall: its centre behind the plane or overlapping beyond it)
    void check() const;

    const settings& config() const { return settings_; }

    //- Switch on the film force of a liquid of viscosity mu between
    //  surfaces closer than range (down to roughness): lubrication.H
    void setLubrication(double mu, double range, double roughness);
    //- Film-force evaluations so far (pairs in the range, not in contact)
    long long lubricationEvaluations() const { return nLubricated_; }
    const contactModel& model() const { return *model_; }

    int nBlocks() const { return int(blocks_.size()); }
    int nElements() const { return int(elementBlock_.size()); }
    int nMaterials() const { return int(materials_.size()); }
    int nShapes() const { return int(shapes_.size()); }
    const std::vector<wall>& walls() const { return walls_; }

    const block& blockAt(int b) const { return blocks_[b]; }
    //- Writable state: changes of x or q are detected by advance() (forces
    //  recomputed); v, omega, fExt, tExt, fixed may be set freely
    block& blockAt(int b) { return blocks_[b]; }
    const shape& shapeOf(int b) const { return shapes_[blocks_[b].shapeI]; }
    const material& materialOf(int b) const
    {
        return materials_[blocks_[b].materialI];
    }
    const materialPair& pairOf(int matA, int matB) const;
    const materialPair& wallPairOf(int mat, int wallI) const;

    vector elementCentre(int b, int e) const;
    //- Rigid velocity of block b at p (periodic: of the image nearest p)
    vector velocityAt(int b, const vector& p) const;

    void setExternal(int b, const vector& F, const vector& T);

    //- Change the velocity and angular velocity of block b by dv, dw (a
    //  momentum exchange with the flow outside the DEM step); nothing for a
    //  fixed, held or sleeping block; in 2D only the in-plane part of dv and
    //  the part of dw about z
    void addVelocity(int b, const vector& dv, const vector& dw);

    //- Hold block b at rest where it is until the time reaches t (> 0; 0:
    //  free now); throws inputError for a negative or non-finite t
    void holdUntil(int b, double t);

    //- Advance by dt in sub-steps (see above)
    void advance(double dt);

    double stableStep() const;
    int lastSubSteps() const { return lastSubSteps_; }
    double time() const { return time_; }

    //- The clock at the start of a run that does not restore a state (the
    //  flow's start time; release times are on this clock)
    void setTime(double t) { time_ = t; }

    //- Where warnings go (default: std::cerr)
    void setWarningHandler(std::function<void(const std::string&)> f)
    {
        warningHandler_ = std::move(f);
    }

    // Diagnostics
    int nContacts() const { return nActiveContacts_; }
    std::vector<contact> contacts() const;   // active contacts (copies)
    long long contactEvaluations() const { return nContactEvaluations_; }
    int nAsleep() const;
    int nHeld() const;                // still waiting for releaseTime
    long long nWakes() const { return nWakes_; }
    double kineticEnergy() const;
    double elasticEnergy() const;     // springs of the current contacts
    double potentialEnergy() const;   // -m g.x summed

    //- Full state at full precision (hexfloat), with contact histories
    void write(std::ostream&) const;

    //- Read a state written by write() into a world set up with the same
    //  materials, shapes, walls and blocks; throws inputError on mismatch
    void read(std::istream&);
};

} // End namespace clumpDEM

#endif
