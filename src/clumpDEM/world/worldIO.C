/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    world::write and world::read: the full state as text, hexfloat, with
    the contact histories.
\*---------------------------------------------------------------------------*/

#include "world.H"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <ostream>

namespace
{
    void put(std::ostream& os, const clumpDEM::vector& v)
    {
        os << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
    }

    struct reader
    {
        std::istream& is;

        std::string word()
        {
            std::string w;
            if (!(is >> w))
            {
                throw clumpDEM::inputError("state: unexpected end of input");
            }
            return w;
        }
        void expect(const std::string& key)
        {
            const std::string w = word();
            if (w != key)
            {
                throw clumpDEM::inputError
                (
                    "state: expected entry " + key + ", found " + w
                );
            }
        }
        double number()
        {
            const std::string w = word();
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (end == w.c_str() || *end != '\0' || !std::isfinite(v))
            {
                throw clumpDEM::inputError("state: bad number " + w);
            }
            return v;
        }
        long long integer()
        {
            const std::string w = word();
            char* end = nullptr;
            const long long v = std::strtoll(w.c_str(), &end, 10);
            if (end == w.c_str() || *end != '\0')
            {
                throw clumpDEM::inputError("state: bad integer " + w);
            }
            return v;
        }
        clumpDEM::vector vec()
        {
            const double x = number(), y = number(), z = number();
            return clumpDEM::vector(x, y, z);
        }
    };
}


void clumpDEM::world::write(std::ostream& os) const
{
    const std::ios::fmtflags flags = os.flags();
    os << std::hexfloat;
    os << "clumpDEMState 3\n"
       << "nDim " << settings_.nDim << " nBlocks " << nBlocks()
       << " nElements " << nElements() << " nWalls " << walls_.size() << '\n'
       << "time " << time_ << '\n'
       << "lastSubSteps " << lastSubSteps_ << '\n'
       << "forcesValid " << int(forcesValid_) << '\n';
    for (int b = 0; b < nBlocks(); ++b)
    {
        const block& k = blocks_[b];
        os << "block " << b << ' ' << k.shapeI << ' ' << k.materialI << ' '
           << int(k.fixed) << ' ' << int(k.asleep) << ' ' << k.calm;
        put(os, k.x);
        put(os, k.v);
        put(os, k.omega);
        os << ' ' << k.q.w() << ' ' << k.q.x() << ' ' << k.q.y() << ' '
           << k.q.z() << ' ' << k.angle;
        put(os, k.fExt);
        put(os, k.tExt);
        put(os, k.fContact);
        put(os, k.tContact);
        put(os, force_[b]);
        put(os, torque_[b]);
        os << '\n';
    }
    // Active contacts (owner element, other, spring, overlap), by owner
    std::vector<std::pair<int, const contact*>> act;
    if (historiesGathered_)
    {
        for (int i = 0; i < int(historyBegin_.size()); ++i)
        {
            for (int k = historyBegin_[i]; k < historyEnd_[i]; ++k)
            {
                act.push_back({i, &histories_[k]});
            }
        }
    }
    else
    {
        for (const neighbour& e : neighbours_)
        {
            if (e.active) act.push_back({e.i, &e.c});
        }
    }
    std::stable_sort
    (
        act.begin(), act.end(),
        [](const auto& a, const auto& b) { return a.first < b.first; }
    );
    os << "contacts " << act.size() << '\n';
    for (const auto& e : act)
    {
        os << e.first << ' ' << e.second->j;
        put(os, e.second->xi);
        os << ' ' << e.second->delta << ' ' << e.second->mass << '\n';
    }
    os << "end\n";
    os.flags(flags);
}


void clumpDEM::world::read(std::istream& is)
{
    reader r{is};
    r.expect("clumpDEMState");
    // Version 1: before sleeping (no asleep and calm entries); 2: before
    // the contacts' effective masses
    const long long version = r.integer();
    if (version < 1 || version > 3)
    {
        throw inputError("state: unknown clumpDEMState version");
    }
    auto match = [&r](const std::string& key, long long want)
    {
        r.expect(key);
        const long long got = r.integer();
        if (got != want)
        {
            throw inputError
            (
                "state: entry " + key + " = " + std::to_string(got)
              + " does not match this world (" + std::to_string(want) + ")"
            );
        }
    };
    match("nDim", settings_.nDim);
    match("nBlocks", nBlocks());
    match("nElements", nElements());
    match("nWalls", walls_.size());
    r.expect("time");
    const double t = r.number();
    r.expect("lastSubSteps");
    const int ls = int(r.integer());
    r.expect("forcesValid");
    const bool fv = r.integer() != 0;

    std::vector<block> blocks = blocks_;
    std::vector<vector> force(nBlocks()), torque(nBlocks());
    for (int b = 0; b < nBlocks(); ++b)
    {
        block& k = blocks[b];
        r.expect("block");
        const std::string where = "state: block " + std::to_string(b);
        if (r.integer() != b || r.integer() != k.shapeI
         || r.integer() != k.materialI)
        {
            throw inputError
            (
                where + ": index, shape or material does not match this world"
            );
        }
        k.fixed = r.integer() != 0;
        k.asleep = version > 1 && r.integer() != 0;
        k.calm = version > 1 ? int(r.integer()) : 0;
        k.x = r.vec();
        k.v = r.vec();
        k.omega = r.vec();
        const double w = r.number(), x = r.number(), y = r.number(),
            z = r.number();
        k.q = quaternion(w, x, y, z);
        k.angle = r.number();
        k.fExt = r.vec();
        k.tExt = r.vec();
        k.fContact = r.vec();
        k.tContact = r.vec();
        force[b] = r.vec();
        torque[b] = r.vec();
    }

    r.expect("contacts");
    const long long nc = r.integer();
    std::vector<contact> contacts;
    std::vector<int> cBegin(nElements(), 0), cEnd(nElements(), 0);
    contacts.reserve(nc);
    int prev = -1;
    for (long long c = 0; c < nc; ++c)
    {
        const long long i = r.integer(), j = r.integer();
        if
        (
            i < prev || i >= nElements() || j >= nElements()
         || j < -int(walls_.size())
        )
        {
            throw inputError
            (
                "state: contact " + std::to_string(c) + " (" + std::to_string(i)
              + ", " + std::to_string(j) + ") does not fit this world"
            );
        }
        if (i != prev) cBegin[i] = int(contacts.size());
        prev = int(i);
        contact k;
        k.j = int(j);
        k.xi = r.vec();
        k.delta = r.number();
        // Version 3: the contact's effective mass at its start; before it,
        // the blocks' masses (the coefficients those runs used)
        if (version > 2)
        {
            k.mass = r.number();
            if (!(k.mass > 0))
            {
                throw inputError
                (
                    "state: contact " + std::to_string(c)
                  + ": effective mass must be > 0"
                );
            }
        }
        else
        {
            const int bi = elementBlock_[i];
            k.mass = massStar(bi, j < 0 ? -1 : elementBlock_[j]);
        }
        k.c = coeffsFor(int(i), int(j), k.mass);
        contacts.push_back(k);
        cEnd[i] = int(contacts.size());
    }
    r.expect("end");

    // Commit
    blocks_ = blocks;
    force_ = force;
    torque_ = torque;
    // The histories are taken over when the neighbour list is rebuilt (at
    // the start of the next advance, as in an uninterrupted run)
    histories_ = contacts;
    historyBegin_ = cBegin;
    historyEnd_ = cEnd;
    neighbours_.clear();
    nActiveContacts_ = int(contacts.size());
    rebuild_ = true;
    historiesGathered_ = true;
    time_ = t;
    lastSubSteps_ = ls;
    forcesValid_ = fv;
    for (int b = 0; b < nBlocks(); ++b)
    {
        const tensor R = blocks_[b].q.toRotationMatrix();
        rotation_[b] = R;
        bodies_[b].inverseInertia = R*inverseInertiaBody_[b]*R.transpose();
        positionAfterAdvance_[b] = blocks_[b].x;
        orientationAfterAdvance_[b] = blocks_[b].q;
    }
    updateExtremes();
}
