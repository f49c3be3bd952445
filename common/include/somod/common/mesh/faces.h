#pragma once

#include <cstdint>
#include <iterator>
#include <optional>
#include <vector>

#include "somod/common/mesh/travel.h"

namespace somod::mesh {

// The render procedure of thesis 3.4 as an iterator: every face once, as the travel that starts
// it (nxt from there goes around it), reached from face to face across shared edges, so that
// consecutive faces are mostly neighbors. Boundary loops are walked but not returned. It marks
// travels, so it holds a marking session; leaving early is allowed (the session clears them).
template <typename Mesh>
class FaceWalk {
public:
    using Dart = typename Mesh::Dart;

    explicit FaceWalk(Mesh& mesh) : mesh_(mesh), session_(mesh) {}

    std::optional<Travel<Mesh>> next()
    {
        for (;;) {
            if (stack_.empty() && !seed())
                return std::nullopt;
            const Dart first = stack_.back();
            stack_.pop_back();
            if (mesh_.marked(first))
                continue;
            Dart d = first;
            do {
                mesh_.mark(d);
                const Dart across = mesh_.sym(d);
                if (!mesh_.marked(across))
                    stack_.push_back(across);
                d = mesh_.nxt(d);
            } while (!(d == first));
            if (!mesh_.onBoundary(first))
                return Travel<Mesh>(mesh_, first);
        }
    }

private:
    // The first travel of a part of the mesh not walked yet: every part is connected, so when its
    // first travel at some vertex is unmarked, none of that part is.
    bool seed()
    {
        for (; seed_ < mesh_.vertexCount(); ++seed_)
            if (mesh_.degree(seed_) > 0 && !mesh_.marked(mesh_.dartAt(seed_))) {
                stack_.push_back(mesh_.dartAt(seed_));
                return true;
            }
        return false;
    }

    Mesh& mesh_;
    MarkScope<Mesh> session_;
    std::vector<Dart> stack_;
    std::uint32_t seed_ = 0;
};

// The faces of a mesh for a range-for: `for (auto face : faces(mesh))`.
template <typename Mesh>
class Faces {
public:
    explicit Faces(Mesh& mesh) : walk_(mesh) {}

    class iterator {
    public:
        using value_type = Travel<Mesh>;
        using difference_type = std::ptrdiff_t;
        iterator() = default;
        explicit iterator(FaceWalk<Mesh>& walk) : walk_(&walk), current_(walk.next()) {}
        const Travel<Mesh>& operator*() const { return *current_; }
        iterator& operator++()
        {
            current_ = walk_->next();
            return *this;
        }
        void operator++(int) { ++*this; }
        friend bool operator==(const iterator& it, std::default_sentinel_t) { return !it.current_; }

    private:
        FaceWalk<Mesh>* walk_ = nullptr;
        std::optional<Travel<Mesh>> current_;
    };

    iterator begin() { return iterator(walk_); }
    std::default_sentinel_t end() const { return {}; }

private:
    FaceWalk<Mesh> walk_;
};

template <typename Mesh>
Faces<Mesh> faces(Mesh& mesh)
{
    return Faces<Mesh>(mesh);
}

// The vertices around a face (or a boundary loop), starting at the travel's vertex.
template <typename Mesh>
std::vector<std::uint32_t> faceVertices(const Travel<Mesh>& start)
{
    std::vector<std::uint32_t> vertices;
    auto t = start;
    do {
        vertices.push_back(t.vertex());
        t = t.nxt();
    } while (!(t == start));
    return vertices;
}

// Each boundary loop as its vertices, in the loop's own direction (clockwise seen from the front:
// the hole is a back face).
template <typename Mesh>
std::vector<std::vector<std::uint32_t>> boundaryLoops(const Mesh& mesh)
{
    std::vector<std::vector<std::uint32_t>> loops;
    for (const auto& dart : mesh.holes())
        loops.push_back(faceVertices(Travel<const Mesh>(mesh, dart)));
    return loops;
}

}  // namespace somod::mesh
