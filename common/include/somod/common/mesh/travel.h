#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <type_traits>

namespace somod::mesh {

// The traverse element of thesis 3.4: an oriented edge seen from one vertex, so it names one
// vertex, one edge and one face. Algorithms walk any mesh (the star-vertex layouts, the
// directed-edge baseline) through it and never touch the arrays. `Mesh` may be const; marking
// then is not available, since it writes into the mesh.
template <typename Mesh>
class Travel {
public:
    using Dart = typename std::remove_const_t<Mesh>::Dart;

    Travel() = default;
    Travel(Mesh& mesh, Dart dart) : mesh_(&mesh), dart_(dart) {}

    // The next travel counterclockwise around the vertex (the next edge and face there).
    Travel rot() const { return {*mesh_, mesh_->rot(dart_)}; }
    // The next travel around the face: its next edge and vertex.
    Travel nxt() const { return {*mesh_, mesh_->nxt(dart_)}; }
    // The same edge from its other end, in the face on the other side: nxt, then rot.
    Travel sym() const { return {*mesh_, mesh_->sym(dart_)}; }
    // The inverses: rot^-1 = sym.nxt, nxt^-1 = rot.sym, sym^-1 = sym (where the mesh knows a
    // shorter way, it takes it).
    Travel rotInv() const
    {
        if constexpr (requires { mesh_->rotInv(dart_); })
            return {*mesh_, mesh_->rotInv(dart_)};
        else
            return sym().nxt();
    }
    Travel nxtInv() const
    {
        if constexpr (requires { mesh_->nxtInv(dart_); })
            return {*mesh_, mesh_->nxtInv(dart_)};
        else
            return rot().sym();
    }
    Travel symInv() const { return sym(); }

    std::uint32_t vertex() const { return mesh_->vertexOf(dart_); }
    // The vertex at the other end of the edge (nxt().vertex(), without walking there).
    std::uint32_t target() const { return mesh_->target(dart_); }
    const Eigen::Vector3f& pnt() const { return mesh_->position(vertex()); }
    // Whether the face is a hole of the mesh (a boundary loop) rather than one of its faces.
    bool onBoundary() const { return mesh_->onBoundary(dart_); }

    void mark() const
        requires(!std::is_const_v<Mesh>)
    {
        mesh_->mark(dart_);
    }
    bool marked() const { return mesh_->marked(dart_); }

    Dart dart() const { return dart_; }
    Mesh& mesh() const { return *mesh_; }

    // Like the thesis' operator==, travels compare by position: those of one mesh only.
    friend bool operator==(const Travel& a, const Travel& b) { return a.dart_ == b.dart_; }

private:
    Mesh* mesh_ = nullptr;
    Dart dart_{};
};

// The first travel at vertex v (rank 0 in the star-vertex layouts); v must have an edge.
template <typename Mesh>
Travel<Mesh> travelAt(Mesh& mesh, std::uint32_t v)
{
    return {mesh, mesh.dartAt(v)};
}

// A marking session for the lifetime of the scope (see StarVertexMesh::mark).
template <typename Mesh>
class MarkScope {
public:
    explicit MarkScope(Mesh& mesh) : mesh_(mesh) { mesh_.beginMarking(); }
    ~MarkScope() { mesh_.endMarking(); }
    MarkScope(const MarkScope&) = delete;
    MarkScope& operator=(const MarkScope&) = delete;

private:
    Mesh& mesh_;
};

}  // namespace somod::mesh
