// `IMAGE = MIRROR INSTANCE normal=(nx, ny, nz) [point=(x, y, z)] [swap=(P, Q, ...)]`: a
// reflected copy of every node, element and surface of an instance. Applied in finish(), when
// every statement has been lowered, on the not-yet-resolved references (pending_), so the
// image's references are the source's with the instance prefix swapped. A connection from the
// instance to a node outside it maps to itself, so it must lie on the plane, unless `swap`
// pairs it with its image (P <-> Q): then the image connects to the partner, and the pair is
// recorded so that lint W1013 checks the partner really is the reflection.
#include <cmath>
#include <cstdint>

#include "frontend/direction.hpp"
#include "frontend/lower.hpp"
#include "ir/heap.hpp"

namespace sinew::frontend {

using support::Code;
using syntax::Stmt;

namespace {
double dot(const ir::Vec3& a, const ir::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
ir::Vec3 reflect_dir(const ir::Vec3& v, const ir::Vec3& n) {
  double d = 2 * dot(v, n);
  return {v[0] - d * n[0], v[1] - d * n[1], v[2] - d * n[2]};
}
ir::Vec3 reflect_point(const ir::Vec3& p, const ir::Vec3& o, const ir::Vec3& n) {
  ir::Vec3 rel{p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  ir::Vec3 r = reflect_dir(rel, n);
  return {r[0] + o[0], r[1] + o[1], r[2] + o[2]};
}
/// Images of images, at most this deep.
constexpr size_t kMaxMirrorDepth = 64;
/// The depth recorded for an image that was not made (too deep): its own images are dropped.
constexpr size_t kFailedMirror = SIZE_MAX;
bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}
}  // namespace

void Lowerer::mirror(const Stmt& s, const NameRef& name) {
  // An image that is not made is broken: uses of its members are not reported as unknown.
  if (!mirror_request(s, name)) broken_names_.insert(name.key);
}

bool Lowerer::mirror_request(const Stmt& s, const NameRef& name) {
  if (!check_args(s, 1, 1, {"normal", "point", "swap"},
                  "IMAGE = MIRROR INSTANCE normal=(x, y, z) [point=(x, y, z)] [swap=(P, Q)]"))
    return false;
  auto src = node_ref(*positional(s)[0]->value, "the mirrored instance");
  const syntax::Arg* normal = keyword(s, "normal");
  if (!src || broken(src->key)) return false;  // a failed instance: reported where it failed
  if (!normal) {
    diags_.emit(Code::missing_argument, s.span, "a mirror needs its plane: `normal=(x, y, z)`",
                "no plane");
    return false;
  }
  auto n = eval_.vector(*normal->value, dims::none, "", "a plane normal");
  ir::Vec3 point{};
  if (const syntax::Arg* p = keyword(s, "point")) {
    auto v = eval_.vector(*p->value, dims::length, "mm", "a point of the plane");
    if (!v) return false;
    point = *v;
  }
  if (!n) return false;
  auto unit = unit_direction(*n);
  if (!unit) {
    diags_.emit(Code::cannot_mirror, normal->value->span, "a mirror plane needs a non-zero normal",
                "zero vector");
    return false;
  }
  // An image of an image copies every provenance frame of its source and adds one: a chain
  // of 2,000 mirrors made 2 GB of frames. Bounded like instances.
  auto depth = mirror_depth_.find(src->key);
  if (depth != mirror_depth_.end() && depth->second == kFailedMirror) {
    mirror_depth_[name.key] = kFailedMirror;  // reported at the mirror that was too deep
    return false;
  }
  const size_t level = depth == mirror_depth_.end() ? 1 : depth->second + 1;
  if (level > kMaxMirrorDepth) {
    mirror_depth_[name.key] = kFailedMirror;
    diags_
        .emit(Code::expansion_limit, src->span,
              "mirrors of mirrors are nested more than " + std::to_string(kMaxMirrorDepth) +
                  " levels deep",
              "an image " + std::to_string(level - 1) + " mirrors deep")
        .help(
            "mirror the instance itself: an image of an image is its source again, or a "
            "rotation");
    return false;
  }
  mirror_depth_[name.key] = level;
  MirrorRequest r;
  if (const syntax::Arg* swap = keyword(s, "swap")) {
    if (!node_refs(*swap, "a swapped node", r.swaps)) return false;
    if (r.swaps.size() % 2 != 0) {
      diags_
          .emit(Code::cannot_mirror, swap->value->span,
                "`swap` pairs nodes with their images: it needs an even number of names",
                std::to_string(r.swaps.size()) + " names")
          .help("write each node next to its image: `swap=(P, P_image, Q, Q_image)`");
      return false;
    }
    if (!check_swaps(r.swaps, src->key)) return false;
  }
  r.image = name;
  r.source = *src;
  r.normal = *unit;
  r.point = point;
  r.span = s.span;
  mirrors_.push_back(std::move(r));
  return true;
}

// A swapped pair is two outside nodes, each in one pair: `swap=(C, C)`, a node in two pairs
// (the first pair used to win silently) and a member of the instance (which the mirror maps to
// its own image anyway: the swap did nothing) are E0340.
bool Lowerer::check_swaps(const std::vector<NameRef>& swaps, const std::string& source) {
  const std::string from = source + ".";
  for (size_t i = 0; i < swaps.size(); ++i) {
    const NameRef& n = swaps[i];
    if (starts_with(n.key, from)) {
      diags_
          .emit(
              Code::cannot_mirror, n.span,
              "`" + n.key + "` is a member of `" + source + "`: the mirror already makes its image",
              "a member of the instance")
          .help("`swap` pairs nodes outside the instance; remove `" + n.key + "` and its partner");
      return false;
    }
    if (i % 2 == 1 && swaps[i - 1].key == n.key) {
      diags_
          .emit(Code::cannot_mirror, n.span, "`" + n.key + "` is paired with itself",
                "the same node")
          .label(swaps[i - 1].span, "first here")
          .help("a node on the plane is its own image and needs no `swap`");
      return false;
    }
    for (size_t k = 0; k < i; ++k) {
      if (swaps[k].key != n.key || (i % 2 == 1 && k == i - 1)) continue;
      diags_
          .emit(Code::cannot_mirror, n.span, "`" + n.key + "` is swapped twice", "in a second pair")
          .note("first paired here: a node has one image", swaps[k].span);
      return false;
    }
  }
  return true;
}

/// The index in r.swaps of the partner of `key`, or -1 when `key` is not swapped.
int Lowerer::swap_partner(const MirrorRequest& r, const std::string& key) const {
  for (size_t i = 0; i + 1 < r.swaps.size(); i += 2) {
    if (r.swaps[i].key == key) return static_cast<int>(i + 1);
    if (r.swaps[i + 1].key == key) return static_cast<int>(i);
  }
  return -1;
}

/// Swapped pairs are mirrored pairs too (for W1013). A name that no connection used is
/// reported here if unknown (a used one is reported where it is resolved).
void Lowerer::record_swaps(const MirrorRequest& r, const std::vector<bool>& used,
                           ir::Mirror& record) {
  for (size_t i = 0; i + 1 < r.swaps.size(); i += 2) {
    auto a = nodes_.find(r.swaps[i].key), b = nodes_.find(r.swaps[i + 1].key);
    if (a != nodes_.end() && b != nodes_.end()) {
      if (a->second.id < 0 || b->second.id < 0) continue;  // a joint with an error
      record.nodes.push_back({ir::NodeId(a->second.id), ir::NodeId(b->second.id)});
      continue;
    }
    for (size_t k : {i, i + 1})
      if (!used[k] && nodes_.find(r.swaps[k].key) == nodes_.end())
        diags_.emit(Code::unknown_joint, r.swaps[k].span, "unknown joint `" + r.swaps[k].key + "`",
                    "not defined");
  }
}

// A cylinder along a bone (`bone=B`) is anchored to the bone's ends once bones are resolved,
// after the mirrors: its image lies along the image of the bone (the image's anchors used to be
// left unset: internal error E0009). A bone outside the instance has no image.
bool Lowerer::mirror_bone_cylinders(const MirrorRequest& r,
                                    const std::unordered_map<int32_t, int32_t>& surface_map) {
  const std::string from = r.source.key + ".", to = r.image.key + ".";
  const size_t n = bone_cylinders_.size();
  for (size_t k = 0; k < n; ++k) {
    auto it = surface_map.find(bone_cylinders_[k].first);
    if (it == surface_map.end()) continue;
    NameRef bone = bone_cylinders_[k].second;
    if (!starts_with(bone.key, from)) {
      diags_
          .emit(Code::cannot_mirror, r.span,
                "cannot mirror `" + r.source.key + "`: its cylinder `" +
                    model_.surfaces[static_cast<size_t>(bone_cylinders_[k].first)].name +
                    "` lies along `" + bone.key + "`, a bone outside the instance",
                "mirrored here")
          .label(bone.span, "the bone is named here")
          .help("anchor the cylinder to nodes instead: `anchor=(A, B)` (on the plane or swapped)");
      return false;
    }
    bone.key = to + bone.key.substr(from.size());
    bone_cylinders_.push_back({it->second, std::move(bone)});
  }
  return true;
}

void Lowerer::apply_mirror(const MirrorRequest& r) {
  const std::string from = r.source.key + ".", to = r.image.key + ".";
  auto map_key = [&](const std::string& k) { return to + k.substr(from.size()); };
  ir::Mirror record;
  record.name = r.image.key;
  record.plane_point = r.point;
  record.plane_normal = r.normal;
  std::string frame = "in instance `" + r.image.key + "` (mirror of `" + r.source.key + "`)";
  // The images of one context share their frames as the sources do: one copy per chain.
  std::unordered_map<const void*, ir::Frames> image_frames;
  auto image_prov = [&](ir::ProvId src) {
    ir::Provenance p = model_.prov(src);
    // The entity and its entry in the source-to-image map (a hash node and a bucket).
    charge(entity_bytes(to.size() + 8) + ir::heap_chunk(24) + 8, r.span);
    auto [it, fresh] = image_frames.try_emplace(p.frames.identity());
    if (fresh) {
      it->second = p.frames;
      it->second.push_back(ir::Frame{frame, r.span});
      for (const ir::Frame& f : it->second) charge(ir::Frames::link_bytes(f), r.span);
    }
    p.frames = it->second;
    model_.provenance.push_back(std::move(p));
    return ir::ProvId(static_cast<int32_t>(model_.provenance.size() - 1));
  };
  std::unordered_map<int32_t, int32_t> node_map, element_map, surface_map;
  size_t n_nodes = model_.nodes.size(), n_elements = model_.elements.size(),
         n_surfaces = model_.surfaces.size();
  for (size_t i = 0; i < n_nodes; ++i) {
    if (!starts_with(model_.nodes[i].name, from)) continue;
    ir::Node img = model_.nodes[i];
    img.name = map_key(img.name);
    img.position = reflect_point(img.position, r.point, r.normal);
    img.axis = reflect_dir(img.axis, r.normal);
    img.flexion = reflect_dir(img.flexion, r.normal);  // like the hinge axis (zero stays zero)
    img.prov = image_prov(model_.nodes[i].prov);
    img.contacts.clear();
    int32_t id = static_cast<int32_t>(model_.nodes.size());
    if (!define(nodes_, NameRef{img.name, r.span}, id, "joint")) continue;
    node_map[static_cast<int32_t>(i)] = id;
    record.nodes.push_back({ir::NodeId(static_cast<int32_t>(i)), ir::NodeId(id)});
    model_.nodes.push_back(std::move(img));
  }
  for (size_t i = 0; i < n_elements; ++i) {
    if (!starts_with(model_.elements[i].name, from)) continue;
    ir::Element img = model_.elements[i];
    img.name = map_key(img.name);
    for (auto& w : img.wraps) w.side = static_cast<int8_t>(-w.side);  // reflection flips sides
    img.prov = image_prov(model_.elements[i].prov);
    int32_t id = static_cast<int32_t>(model_.elements.size());
    if (!define(elements_, NameRef{img.name, r.span}, id, "link")) continue;
    element_map[static_cast<int32_t>(i)] = id;
    record.elements.push_back({ir::ElementId(static_cast<int32_t>(i)), ir::ElementId(id)});
    model_.elements.push_back(std::move(img));
  }
  for (size_t i = 0; i < n_surfaces; ++i) {
    if (!starts_with(model_.surfaces[i].name, from)) continue;
    ir::Surface img = model_.surfaces[i];
    img.name = map_key(img.name);
    img.center = reflect_point(img.center, r.point, r.normal);
    img.axis = reflect_dir(img.axis, r.normal);
    img.prov = image_prov(model_.surfaces[i].prov);
    int32_t id = static_cast<int32_t>(model_.surfaces.size());
    if (!define(surfaces_, NameRef{img.name, r.span}, id, "surface")) continue;
    surface_map[static_cast<int32_t>(i)] = id;
    model_.surfaces.push_back(std::move(img));
  }
  if (!mirror_bone_cylinders(r, surface_map)) return;
  if (node_map.empty() && element_map.empty() && surface_map.empty()) {
    diags_
        .emit(Code::cannot_mirror, r.source.span,
              "`" + r.source.key + "` is not an instance: there is nothing to mirror",
              "no nodes, links or surfaces named `" + from + "*`")
        .help("MIRROR reflects an instance of a submodel");
    return;
  }
  // Copy the source's references for the image, swapping the prefix.
  std::vector<bool> swap_used(r.swaps.size(), false);
  size_t n_pending = pending_.size();
  for (size_t k = 0; k < n_pending; ++k) {
    Pending p = pending_[k];
    const std::unordered_map<int32_t, int32_t>* owners =
        (p.slot == Pending::element_path || p.slot == Pending::wrap_surface)     ? &element_map
        : (p.slot == Pending::insertion_bone || p.slot == Pending::node_contact) ? &node_map
        : p.slot == Pending::surface_anchor                                      ? &surface_map
                                                                                 : nullptr;
    if (!owners) continue;
    auto it = owners->find(p.owner);
    if (it == owners->end()) continue;
    p.owner = it->second;
    if (starts_with(p.ref.key, from)) {
      p.ref.key = map_key(p.ref.key);
    } else if (int partner = swap_partner(r, p.ref.key); partner >= 0) {
      p.ref = r.swaps[static_cast<size_t>(partner)];
      swap_used[static_cast<size_t>(partner)] = true;
    } else if (p.slot == Pending::element_path || p.slot == Pending::surface_anchor) {
      // A connection to a node outside the instance maps to itself: it must be on the plane.
      auto outside = nodes_.find(p.ref.key);
      if (outside != nodes_.end() && outside->second.id >= 0) {
        const auto& pos = model_.nodes[static_cast<size_t>(outside->second.id)].position;
        ir::Vec3 rel{pos[0] - r.point[0], pos[1] - r.point[1], pos[2] - r.point[2]};
        double off = std::abs(dot(rel, r.normal));
        if (off > 1e-9 * (1 + std::sqrt(dot(pos, pos)))) {
          diags_
              .emit(Code::cannot_mirror, r.span,
                    "cannot mirror `" + r.source.key + "`: it is connected to `" + p.ref.key +
                        "`, which is off the mirror plane",
                    "mirrored here")
              .label(p.ref.span, "connected here")
              .note("the image would need the reflection of `" + p.ref.key +
                    "`; pass a node on the plane through the port, or pair it with its image: "
                    "`swap=(" +
                    p.ref.key + ", IMAGE)`");
          return;
        }
      }
    }
    charge(sizeof(Pending) + ir::string_heap(p.ref.key), r.span);
    pending_.push_back(std::move(p));
  }
  record_swaps(r, swap_used, record);
  record.prov = provenance(r.span);
  model_.mirrors.push_back(std::move(record));
}

}  // namespace sinew::frontend
