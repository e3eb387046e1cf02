#include <catch2/catch.hpp>

#include <string>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/sim/world.h"
#include "core/sim/world_file.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp;
using namespace kgp::sim;
using namespace kgp::sim::testing;

namespace {

// The first diagnostic of parsing `text`, formatted as the CLI would print it (or "" if ok).
std::string FirstError(const std::string& text) {
  WorldDef def;
  base::Diagnostics ds;
  if (ParseWorld(text, &def, &ds)) return "";
  REQUIRE(!ds.empty());
  return base::FormatDiagnostic("w.json", ds[0]);
}

}  // namespace

TEST_CASE("the default world loads and round-trips", "[sim][files]") {
  std::string text = ReadText(SourcePath("assets/worlds/default.json"));
  WorldDef def;
  base::Diagnostics ds;
  REQUIRE(ParseWorld(text, &def, &ds));
  CHECK(ds.empty());
  CHECK(def.objects.size() == 9);
  CHECK(def.robots.size() == 1);
  std::string saved = SerializeWorld(def);
  WorldDef again;
  REQUIRE(ParseWorld(saved, &again, &ds));
  CHECK(SerializeWorld(again) == saved);
}

TEST_CASE("every field survives a save and load", "[sim][files]") {
  WorldDef w;
  w.name = "all fields";
  w.size = {1200, 800};
  w.stepMs = 50;
  w.substeps = 4;
  w.lightOcclusion = true;
  w.khepera.maxCommand = 20;
  w.khepera.maxAcceleration = 400;
  w.khepera.irRays = 5;
  w.noise = {0.01, 0.2, 0};
  ObjectDef box;
  box.type = ObjectType::kBox;
  box.pos = {600.25, 400.125};
  box.size = {40, 70};
  box.angle = 12.5;
  box.mass = 120;
  box.friction = 0.8;
  ObjectDef lamp;
  lamp.type = ObjectType::kLamp;
  lamp.pos = {100, 100};
  lamp.intensity = 0.5;
  lamp.range = 300;
  ObjectDef light;
  light.type = ObjectType::kLightBox;
  light.pos = {900, 700};
  light.size = {30, 30};
  ObjectDef cork;
  cork.type = ObjectType::kCork;
  cork.pos = {300, 300};
  cork.radius = 12;
  w.objects = {Brick({50, 60}, {20, 50}, -45), box, lamp, light, cork};
  w.robots = {{{200, 200}, 45.5}, {{1000, 700}, -90}};
  std::string text = SerializeWorld(w);
  WorldDef back;
  base::Diagnostics ds;
  REQUIRE(ParseWorld(text, &back, &ds));
  CHECK(SerializeWorld(back) == text);
  CHECK(back.objects[1].mass == 120);
  CHECK(back.objects[2].range == 300);
  CHECK(back.robots[1].heading == -90);
  CHECK(back.khepera.irRays == 5);
  CHECK(back.khepera.maxAcceleration == 400);
  CHECK(back.lightOcclusion);
}

TEST_CASE("a world edited during a run saves where things are now", "[sim][files]") {
  World world(EmptyArena({100, 100}, 0), 1);
  ObjectId brick = world.AddObject(Brick({500, 500}, {20, 50}));
  world.MoveObject(brick, {700, 300}, 30);
  for (int i = 0; i < 10; ++i) {
    world.SetMotors(world.RobotAt(0), {5, 5});
    world.Step();
  }
  WorldDef saved = world.ToDef();
  REQUIRE(saved.objects.size() == 1);
  CHECK(saved.objects[0].pos.x == 700);
  CHECK(saved.objects[0].angle == 30);
  CHECK(saved.robots[0].pos.x == Approx(140));
}

TEST_CASE("bad world files give located errors", "[sim][files]") {
  CHECK(FirstError(R"({"kgp": "world/1", "size": [1000, 1000],})") ==
        "w.json:1:41: invalid JSON: expected object key - unexpected '}'; expected string literal");
  CHECK(FirstError(R"({"size": [1000, 1000]})") == "w.json: /: missing required key 'kgp'");
  CHECK(FirstError(R"({"kgp": "world/2"})") == "w.json: /kgp: expected \"world/1\", found \"world/2\"");
  CHECK(FirstError(R"({"kgp": "world/1", "sise": [1, 2]})") == "w.json: /sise: unknown key 'sise'");
  CHECK(FirstError(R"({"kgp": "world/1", "size": [10, 1000]})") ==
        "w.json: /size: expected [width, height] with both in [100, 100000] mm");
  CHECK(FirstError(R"({"kgp": "world/1", "size": "big"})") ==
        "w.json: /size: expected an array of two numbers, found a string");
  CHECK(FirstError(R"({"kgp": "world/1", "objects": [{"type": "brick"}]})") ==
        "w.json: /objects/0: missing required key 'pos'");
  CHECK(FirstError(R"({"kgp": "world/1", "objects": [{"type": "rock", "pos": [1, 2]}]})") ==
        "w.json: /objects/0/type: unknown object type 'rock' (expected brick, cork, box, lamp or lightbox)");
  CHECK(FirstError(R"({"kgp": "world/1", "objects": [{"type": "lamp", "pos": [1, 2], "size": [3, 4]}]})") ==
        "w.json: /objects/0/size: 'size' does not apply to a lamp");
  // A box of no area has no density (Box2D would compute NaN positions).
  CHECK(FirstError(R"({"kgp": "world/1", "objects": [{"type": "box", "pos": [100, 100], "size": [1e-320, 40]}]})") ==
        "w.json: /objects/0/size: expected [width, height] with both in [1, 100000] mm");
  CHECK(FirstError(R"({"kgp": "world/1", "objects": [{"type": "box", "pos": [100, 100], "mass": -1}]})") ==
        "w.json: /objects/0/mass: value -1 is out of range [0.1, 1000000]");
  CHECK(FirstError(R"({"kgp": "world/1", "robots": [{"pos": [5, 500]}]})") ==
        "w.json: /robots/0/pos: the robot does not fit inside the arena there");
  CHECK(FirstError(R"({"kgp": "world/1", "khepera": {"max_command": 200}})") ==
        "w.json: /khepera/max_command: value 200 is out of range [1, 127]");
  CHECK(FirstError(R"({"kgp": "world/1", "khepera": {"max_acceleration": -1}})") ==
        "w.json: /khepera/max_acceleration: value -1 is out of range [0, 1000000]");
  CHECK(FirstError(R"({"kgp": "world/1", "substeps": 1.5})") ==
        "w.json: /substeps: expected an integer, found a fraction");
  CHECK(FirstError("[1, 2]") == "w.json: /: expected an object, found an array");
  CHECK(FirstError(std::string(100, '[') + std::string(100, ']')) ==
        "w.json:1:65: nesting deeper than 64 levels");
  CHECK(FirstError("") == "w.json:1:1: invalid JSON: expected value - unexpected end of input; expected '[', "
                          "'{', or a literal");
}

TEST_CASE("several problems are reported in one pass", "[sim][files]") {
  WorldDef def;
  base::Diagnostics ds;
  CHECK_FALSE(ParseWorld(R"({"kgp": "world/1", "size": [1, 1], "noise": {"ir": 2}, "colour": 1})", &def, &ds));
  CHECK(ds.size() == 3);
}

TEST_CASE("classic Khepera Simulator worlds import in both dialects", "[sim][files]") {
  for (const char* name : {"classic_a.world", "classic_b.world"}) {
    INFO(name);
    WorldDef def;
    base::Diagnostics ds;
    REQUIRE(ParseClassicWorld(ReadText(SourcePath(std::string("tests/sim/fixtures/") + name)), &def, &ds));
    CHECK(def.size.x == 1000);
    REQUIRE(def.objects.size() == 4);
    CHECK(def.objects[0].type == ObjectType::kBrick);
    CHECK(def.objects[0].pos.x == 100);
    CHECK(def.objects[0].pos.y == 800);  // y flipped
    CHECK(def.objects[0].size.x == 20);
    CHECK(def.objects[0].size.y == 50);
    CHECK(def.objects[1].angle == -90);  // clockwise on screen = counter-clockwise negated
    CHECK(def.objects[2].type == ObjectType::kLamp);
    CHECK(def.objects[3].type == ObjectType::kCork);
    CHECK(def.objects[3].radius == 8);
    REQUIRE(def.robots.size() == 1);
    CHECK(def.robots[0].pos.x == 500);
    CHECK(def.robots[0].heading == 90);
    // The result is a valid world/1 file.
    WorldDef back;
    REQUIRE(ParseWorld(SerializeWorld(def), &back, &ds));
  }
}

TEST_CASE("bad classic worlds give located errors", "[sim][files]") {
  std::string good = ReadText(SourcePath("tests/sim/fixtures/classic_a.world"));
  WorldDef def;
  base::Diagnostics ds;
  CHECK_FALSE(ParseClassicWorld("only\ntwo lines\n", &def, &ds));
  CHECK(ds.back().message == "file ends inside the 7-line header");
  CHECK_FALSE(ParseClassicWorld(good.substr(0, 2000), &def, &ds));
  CHECK(ds.back().message.find("file ends inside the bitmap") == 0);
  CHECK_FALSE(ParseClassicWorld(good + "0,1,2\n", &def, &ds));
  CHECK(ds.back().message == "incomplete record: expected type,x,y,angle,more");
  CHECK_FALSE(ParseClassicWorld(good + "7,1,2,3,4\n", &def, &ds));
  CHECK(ds.back().message == "unknown object type 7 (0 brick, 1 lamp, 2 cork)");
  for (const char* type : {"1e300", "-1", "1.5", "-1e300"}) {
    CHECK_FALSE(ParseClassicWorld(good + type + ",1,2,3,4\n", &def, &ds));  // no out-of-range conversion
    CHECK(ds.back().message == "unknown object type " + std::string(type) + " (0 brick, 1 lamp, 2 cork)");
  }
  CHECK(ds.back().line == 412);
  CHECK(ds.back().column == 1);
}

TEST_CASE("imported classic worlds are always worlds kgp accepts", "[sim][files]") {
  std::string good = ReadText(SourcePath("tests/sim/fixtures/classic_a.world"));
  WorldDef def;
  base::Diagnostics ds;
  for (const char* record : {"0,-5,100,0,0\n", "0,100,1000.5,0,0\n", "1,1e300,5,0,0\n"}) {
    INFO(record);
    CHECK_FALSE(ParseClassicWorld(good + record, &def, &ds));
    CHECK(ds.back().message.find("lies outside the 1000 x 1000 arena") != std::string::npos);
    CHECK(ds.back().column == 3);  // at the x field
  }
  // A huge or negative angle is a rotation like any other.
  REQUIRE(ParseClassicWorld(good + "0,100,100,1e300,0\n0,100,100,-450,0\n0,100,100,3690,0\n", &def, &ds));
  const std::size_t n = def.objects.size();
  CHECK(def.objects[n - 2].angle == 90);   // -(-450) = 450 = 90
  CHECK(def.objects[n - 1].angle == -90);  // -3690 = -90
  for (const ObjectDef& o : def.objects) {
    CHECK(o.angle >= -180);
    CHECK(o.angle < 180);
  }
  WorldDef back;
  REQUIRE(ParseWorld(SerializeWorld(def), &back, &ds));
  // More objects than a world holds.
  std::string many = good;
  for (int i = 0; i <= kMaxObjects; ++i) many += "2,500,500,0,0\n";
  CHECK_FALSE(ParseClassicWorld(many, &def, &ds));
  CHECK(ds.back().message == std::to_string(kMaxObjects + 5) + " objects: a world holds at most 1024");
}

TEST_CASE("worlds hold at most kMaxRobots robots and kMaxObjects objects", "[sim][files]") {
  auto world = [](int robots, int objects) {
    base::Json j = {{"kgp", "world/1"}, {"size", {1000, 1000}}, {"robots", base::Json::array()},
                    {"objects", base::Json::array()}};
    for (int i = 0; i < robots; ++i) j["robots"].push_back({{"pos", {500, 500}}});
    for (int i = 0; i < objects; ++i) j["objects"].push_back({{"type", "cork"}, {"pos", {100, 100}}});
    return base::DumpJson(j);
  };
  WorldDef def;
  base::Diagnostics ds;
  REQUIRE(ParseWorld(world(kMaxRobots, kMaxObjects), &def, &ds));
  CHECK_FALSE(ParseWorld(world(kMaxRobots + 1, 0), &def, &ds));
  CHECK(ds.back().path == "/robots");
  CHECK(ds.back().message == "101 robots: a world holds at most 100");
  CHECK_FALSE(ParseWorld(world(1, kMaxObjects + 1), &def, &ds));
  CHECK(ds.back().path == "/objects");
  CHECK(ds.back().message == "1025 objects: a world holds at most 1024");
  // Edits are held to the same limits.
  ParseWorld(world(kMaxRobots, kMaxObjects), &def, &ds);
  World full(def, 1);
  ObjectDef cork;
  cork.type = ObjectType::kCork;
  cork.pos = {200, 200};
  CHECK(full.FindObject(full.AddObject(cork)) == nullptr);
  CHECK(full.FindRobot(full.AddRobot(RobotDef{})) == nullptr);
  CHECK(full.Objects().size() == static_cast<std::size_t>(kMaxObjects));
  CHECK(full.RobotCount() == static_cast<std::size_t>(kMaxRobots));
}

TEST_CASE("a robot drives at most kMaxMoveMmPerStep in one control step", "[sim][files]") {
  auto world = [](double speedPerUnit, double stepMs) {
    base::Json j = {{"kgp", "world/1"}, {"step_ms", stepMs},
                    {"khepera", {{"speed_per_unit", speedPerUnit}, {"max_command", 127}}}};
    return base::DumpJson(j);
  };
  WorldDef def;
  base::Diagnostics ds;
  CHECK(ParseWorld(world(8, 100), &def, &ds));    // the real Khepera: 101.6 mm
  CHECK(ParseWorld(world(39, 100), &def, &ds));   // 495.3 mm
  CHECK_FALSE(ParseWorld(world(8, 1000), &def, &ds));  // 1016 mm: one-second steps at full speed
  REQUIRE(ds.size() == 1);
  CHECK(ds.back().path == "/khepera/speed_per_unit");
  CHECK(ds.back().message ==
        "at full speed a robot would move 1016 mm in one control step (speed_per_unit x max_command x step_ms / 1000); "
        "at most 500 mm");
  CHECK_FALSE(ParseWorld(world(1000, 100), &def, &ds));
}
