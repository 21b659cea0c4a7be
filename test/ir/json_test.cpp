#include "ir/json.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "sample_model.hpp"

using namespace sinew;
using nlohmann::json;

TEST_CASE("IR JSON carries the version and every field", "[ir][json]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  json j = json::parse(ir::to_json(m, &sm));
  CHECK(j["sinew_ir_version"] == 1);
  CHECK(j["source"] == "m.sinew");
  REQUIRE(j["nodes"].size() == 4);
  const json& ins = j["nodes"][3];
  for (const char* key :
       {"name", "kind", "position_mm", "radius_mm", "axis", "flexion_axis", "bone", "t", "contacts", "prov"})
    CHECK(ins.contains(key));
  CHECK(ins["kind"] == "insertion");
  CHECK(ins["bone"] == 0);
  CHECK(ins["t"] == 0.5);
  CHECK(j["nodes"][0]["bone"].is_null());
  const json& tendon = j["elements"][1];
  for (const char* key : {"name", "kind", "path", "rest_length_mm", "modulus_N_per_mm2",
                          "radius_mm", "law", "wraps", "prov"})
    CHECK(tendon.contains(key));
  CHECK(tendon["path"] == json::array({0, 1}));
  CHECK(tendon["law"]["kind"] == "tension_linear");
  CHECK(tendon["law"]["ea_N"] == 785.398);
  CHECK(tendon["wraps"][0]["side"] == 1);
  CHECK(j["surfaces"][0]["center_mm"] == json::array({5, 1, 0}));
  CHECK(j["surfaces"][0]["anchor_a"].is_null());
  const json& c = j["cases"][0];
  CHECK(c["mode"] == "posture");
  CHECK(c["muscles"][0]["force_N"] == 25.0);
  CHECK(c["muscles"][0]["rest_length_mm"].is_null());
  CHECK(c["loads"][0]["force_N"] == json::array({0, -1, 0}));
  CHECK(j["reports"] == json::array({1}));
  CHECK(j["params"][0]["unit"] == "mm");
  CHECK(j["variants"][0]["choices"] == json::array({"a", "b"}));
  CHECK(j["submodels"].is_array());
  CHECK(j["mirrors"].is_array());
  const json& prov = j["provenance"][1];
  CHECK(prov["span"]["line"] == 2);
  CHECK(prov["span"]["file"] == "m.sinew");
  CHECK(prov["frames"][0]["what"] == "loop `i = 3`");
}

TEST_CASE("IR JSON writes a non-finite value as null, never NaN", "[ir][json]") {
  support::SourceManager sm;
  ir::Model m = test::sample_model(sm);
  m.nodes[1].position[0] = std::numeric_limits<double>::quiet_NaN();
  json j = json::parse(ir::to_json(m));
  CHECK(j["nodes"][1]["position_mm"][0].is_null());
}
