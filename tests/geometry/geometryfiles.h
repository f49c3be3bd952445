#pragma once

// Geometry files the tests write: glTF (embedded and binary), Collada, OBJ, STL, PLY, OFF, each
// small enough to count by hand.
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace somod::test {

inline std::string base64(const std::string& bytes)
{
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const auto n = (std::uint32_t(std::uint8_t(bytes[i])) << 16) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8) |
                       std::uint8_t(bytes[i + 2]);
        for (int shift = 18; shift >= 0; shift -= 6)
            out += digits[(n >> shift) & 63];
    }
    if (i < bytes.size()) {
        auto n = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size())
            n |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// A closed tetrahedron, counterclockwise seen from outside: 4 vertices, 4 triangles, corners at
// the origin and at 1 on each axis (in the file's units).
inline const std::array<float, 12> tetrahedronPositions{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
inline const std::array<std::uint16_t, 12> tetrahedronIndices{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

inline std::string tetrahedronBuffer()
{
    std::string bytes(sizeof tetrahedronPositions + sizeof tetrahedronIndices, '\0');
    std::memcpy(bytes.data(), tetrahedronPositions.data(), sizeof tetrahedronPositions);
    std::memcpy(bytes.data() + sizeof tetrahedronPositions, tetrahedronIndices.data(), sizeof tetrahedronIndices);
    return bytes;
}

// glTF 2.0 JSON for the tetrahedron under one node with `nodeExtras` (e.g. a translation);
// `uri` is the buffer's uri member (a data URI for .gltf, absent for .glb).
inline std::string tetrahedronGltfJson(const std::string& nodeExtras, const std::string& uri)
{
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0)" + nodeExtras + R"(}],
  "meshes": [{"name": "tetrahedron", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
  "materials": [{"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.1, 0.1, 0.5]}}],
  "buffers": [{"byteLength": 72)" + uri + R"(}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";
}

inline std::string tetrahedronGltf(const std::string& nodeExtras = "")
{
    return tetrahedronGltfJson(nodeExtras, R"(, "uri": "data:application/octet-stream;base64,)" +
                                               base64(tetrahedronBuffer()) + "\"");
}

inline void appendWord(std::string& out, std::uint32_t word)
{
    for (int i = 0; i < 4; ++i)
        out += char((word >> (8 * i)) & 0xff);
}

// The same in the binary container: header, JSON chunk, BIN chunk (each padded to 4 bytes).
inline std::string tetrahedronGlb(const std::string& nodeExtras = "")
{
    std::string json = tetrahedronGltfJson(nodeExtras, "");
    while (json.size() % 4 != 0)
        json += ' ';
    const std::string bin = tetrahedronBuffer();  // 72 bytes, already aligned
    std::string out = "glTF";
    appendWord(out, 2);
    appendWord(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    appendWord(out, static_cast<std::uint32_t>(json.size()));
    out += "JSON";
    out += json;
    appendWord(out, static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4);
    out += bin;
    return out;
}

// The tetrahedron in Collada with a <unit> and an <up_axis>.
inline std::string tetrahedronCollada(double metersPerUnit, const std::string& upAxis)
{
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="unit" meter=")" + std::to_string(metersPerUnit) + R"("/><up_axis>)" + upAxis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet"><mesh>
      <source id="tet-pos"><float_array id="tet-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
        <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n"><instance_geometry url="#tet"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

// A box of 100 x 200 x 300 from the origin, six quads with a normal each: 24 vertices once
// split by normal, 12 triangles.
inline const char* boxObj = R"(# a box
v 0 0 0
v 100 0 0
v 0 200 0
v 100 200 0
v 0 0 300
v 100 0 300
v 0 200 300
v 100 200 300
vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn -1 0 0
vn 1 0 0
f 1//1 3//1 4//1 2//1
f 5//2 6//2 8//2 7//2
f 1//3 2//3 6//3 5//3
f 3//4 7//4 8//4 4//4
f 1//5 5//5 7//5 3//5
f 2//6 4//6 8//6 6//6
)";

}  // namespace somod::test
