#include "repl/session.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "vision/image_io.h"
#include "world/random.h"
#include "tests/temp_path.h"

namespace els {
namespace {

struct Captured {
  std::vector<std::string> out, err;
  Session session;
  explicit Captured(bool json = false, bool keep_going = false)
      : session(SessionOptions{json, keep_going, /*echo=*/false, [this](std::string_view s) { out.emplace_back(s); },
                               [this](std::string_view s) { err.emplace_back(s); }, {}, ELS_SOURCE_DIR}) {}
};

TEST(SessionTest, GenerateThenShowListsTheObjects) {
  Captured c;
  ASSERT_TRUE(c.session.Run("scene generate --objects 3 --seed 4; scene show").ok());
  EXPECT_EQ(c.session.scene().size(), 3u);
  ASSERT_EQ(c.out.size(), 6u);
  EXPECT_EQ(c.out[0], "generated 3 objects (seed 4)");
  EXPECT_EQ(c.out[1], "3 objects (metres, degrees; x right, y behind, z up)");
  EXPECT_TRUE(c.err.empty());
}

TEST(SessionTest, UnknownCommandSuggestsAndKeepsTheScene) {
  Captured c;
  ASSERT_TRUE(c.session.Run("scene generate --seed 1").ok());
  const Scene before = c.session.scene();
  const Status s = c.session.Run("scene genrate --objects 2");
  EXPECT_FALSE(s.ok());
  ASSERT_EQ(c.err.size(), 1u);
  EXPECT_EQ(c.err[0], "error: unknown command \"scene genrate\" (did you mean \"scene generate\"?)");
  EXPECT_EQ(c.session.scene(), before);
  EXPECT_FALSE(c.session.Run("scene generate --objects 0").ok());
  EXPECT_EQ(c.err[1], "error: scene generate: --objects expects an integer from 1 to 10, got \"0\"");
  EXPECT_EQ(c.session.scene(), before);
}

// A Ctrl-C during a command that never polls for it (here: while "set"
// prints) stops the script after that command, with or without keep_going.
TEST(SessionTest, CtrlCDuringACommandThatDoesNotPollStopsTheScript) {
  for (bool keep_going : {false, true}) {
    Session::ClearInterrupt();
    std::vector<std::string> out, err;
    Session session(SessionOptions{false, keep_going, false,
                                   [&](std::string_view s) {
                                     out.emplace_back(s);
                                     Session::Interrupt();
                                   },
                                   [&](std::string_view s) { err.emplace_back(s); }, {}, ELS_SOURCE_DIR});
    const Status s = session.RunScript("set seed 3; set seed 4\nset seed 5\n", "t.els");
    EXPECT_EQ(s.code(), StatusCode::kInterrupted);
    EXPECT_EQ(s.message(), "t.els:1");
    EXPECT_EQ(out, (std::vector<std::string>{"seed 3"}));
    EXPECT_EQ(err, (std::vector<std::string>{"t.els:1: interrupted (Ctrl-C) before \"set seed 4\""}));
    EXPECT_TRUE(session.Run("set").ok()) << "a typed line after the script runs";
  }
  Session::ClearInterrupt();  // its output interrupted again; the next test starts clear
}

TEST(SessionTest, ScriptsReadLinesAsTheyArriveAndSkipAByteOrderMark) {
  Captured c;
  std::vector<std::string> lines = {"\xEF\xBB\xBFset seed 3", "set"};
  size_t next = 0;
  const Status s = c.session.RunScript(
      [&]() -> std::optional<std::string_view> {
        if (next == 1) {
          EXPECT_EQ(c.out.size(), 1u) << "line 1 ran before line 2 was read";
        }
        if (next == lines.size()) return std::nullopt;
        return lines[next++];
      },
      "<stdin>");
  EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(c.out.front(), "seed 3");
}

TEST(SessionTest, ScriptsStopAtTheFirstErrorWithFileAndLine) {
  Captured c;
  const Status s = c.session.RunScript("set seed 3\n# a comment\nscene lod x.json\nscene generate\n", "t.els");
  EXPECT_EQ(s.message(), "t.els:3");
  ASSERT_EQ(c.err.size(), 1u);
  EXPECT_EQ(c.err[0], "t.els:3: unknown command \"scene lod\" (did you mean \"scene load\"?)");
  EXPECT_TRUE(c.session.scene().empty()) << "line 4 must not run";
}

TEST(SessionTest, KeepGoingRunsEveryLineButStillFails) {
  Captured c(false, true);
  const Status s = c.session.RunScript("bogus\nscene generate --seed 2 --objects 2\n", "t.els");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(c.session.scene().size(), 2u);
}

TEST(SessionTest, JsonModePrintsOneObjectPerCommand) {
  Captured c(true);
  EXPECT_TRUE(c.session.Run("scene generate --seed 1 --objects 2").ok());
  EXPECT_FALSE(c.session.Run("scene load /nonexistent.json").ok());
  ASSERT_EQ(c.out.size(), 2u);
  const nlohmann::json ok = nlohmann::json::parse(c.out[0]);
  EXPECT_EQ(ok["command"], "scene generate");
  EXPECT_EQ(ok["ok"], true);
  EXPECT_EQ(ok["objects"].size(), 2u);
  EXPECT_EQ(ok["seed"], 1);
  const nlohmann::json bad = nlohmann::json::parse(c.out[1]);
  EXPECT_EQ(bad["ok"], false);
  EXPECT_EQ(bad["error"], "scene load: /nonexistent.json: cannot open: No such file or directory");
}

TEST(SessionTest, SameSeedSameOutput) {
  Captured a, b;
  ASSERT_TRUE(a.session.Run("set seed 9; scene generate; scene show").ok());
  ASSERT_TRUE(b.session.Run("set seed 9; scene generate; scene show").ok());
  EXPECT_EQ(a.out, b.out);
}

// An imagined scene, rendered and loaded, is compared with its own map: each
// imagined object should be matched by appearance alone (G_A's draw painted
// in the canvas, against the proposals' crops) to the proposal at its own
// place. Some objects have none (hidden, or a proposal off by more than
// 0.35 m); of those that do, at least 85% must be matched to it.
TEST(SessionTest, CompareMatchesAnImaginedSceneToItsOwnRender) {
  const std::string dir = TempPath("els_compare_test").string();
  std::filesystem::create_directories(dir);
  const char* colours[] = {"red", "blue", "green", "yellow", "purple", "cyan", "gray", "brown"};
  const char* shapes[] = {"cube", "sphere", "cylinder"};
  const char* relations[] = {"left of", "right of", "behind", "in front of"};
  Rng rng(11);
  int own = 0, matched = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<std::string> objects;
    const int n = 2 + trial % 3;
    while (static_cast<int>(objects.size()) < n) {
      const std::string o = std::string(colours[rng.Index(8)]) + " " + shapes[rng.Index(3)];
      if (std::find(objects.begin(), objects.end(), o) == objects.end()) objects.push_back(o);
    }
    std::string text;
    for (int i = 1; i < n; ++i)
      text += std::string(i > 1 ? ", " : "") + "a " + objects[i] + " is " + relations[rng.Index(4)] +
              (i > 1 ? " the " : " a ") + objects[rng.Index(i)];
    Captured c(true);
    const std::string prefix = dir + "/v";
    ASSERT_TRUE(c.session
                    .Run("set seed " + std::to_string(trial) + "; imagine " + text + "; render -o " + prefix +
                         " --view " + std::to_string(70 * trial % 360) + ",40; load rgbd " + prefix + "_rgb.png " +
                         prefix + "_depth.png " + prefix + "_camera.json; propose; compare")
                    .ok())
        << text;
    ASSERT_EQ(c.out.size(), 6u);
    const nlohmann::json scene = nlohmann::json::parse(c.out[1])["scene"],
                         proposals = nlohmann::json::parse(c.out[4])["proposals"],
                         matches = nlohmann::json::parse(c.out[5])["matches"];
    auto near = [](const nlohmann::json& a, const nlohmann::json& b) {
      return std::hypot(a[0].get<double>() - b[0].get<double>(), a[1].get<double>() - b[1].get<double>()) < 0.35;
    };
    for (const nlohmann::json& m : matches) {
      const nlohmann::json& centre = scene[m["imagined"].get<int>() - 1]["center"];
      if (std::none_of(proposals.begin(), proposals.end(),
                       [&](const nlohmann::json& p) { return near(centre, p["box"]["center"]); }))
        continue;
      ++own;
      matched += near(centre, proposals[m["proposal"].get<int>() - 1]["box"]["center"]);
    }
  }
  std::filesystem::remove_all(dir);
  EXPECT_GE(own, 20);
  EXPECT_GE(matched, 0.85 * own) << matched << " of " << own << " imagined objects with a proposal of their own";
}

// The grounded box belongs to the loaded cameras' world: "snapshot --map"
// draws it, "snapshot --imagined" (another world, the canvas) does not.
TEST(SessionTest, TheImaginedCanvasIsDrawnWithoutTheGroundedBox) {
  const std::string dir = TempPath("els_canvas_test").string();
  std::filesystem::create_directories(dir);
  Captured c;
  ASSERT_TRUE(c.session
                  .Run("scene generate --seed 7; render -o " + dir + "/v; load rgbd " + dir + "/v_rgb.png " + dir +
                       "/v_depth.png " + dir + "/v_camera.json; ground the purple cube right of the gray cube; "
                       "imagine a red cube is left of a blue sphere; snapshot " + dir + "/map.png --map; snapshot " +
                       dir + "/canvas.png --imagined")
                  .ok());
  auto green = [](const std::string& path) {
    const ImageRgb8 image = ReadRgbPng(path).value();
    int n = 0;
    for (int v = 0; v < image.height; ++v)
      for (int u = 0; u < image.width; ++u)
        n += image.at(u, v, 0) == 40 && image.at(u, v, 1) == 255 && image.at(u, v, 2) == 40;
    return n;
  };
  EXPECT_GT(green(dir + "/map.png"), 100);
  EXPECT_EQ(green(dir + "/canvas.png"), 0);
  std::filesystem::remove_all(dir);
}

TEST(SessionTest, IncompleteInputAsksForMore) {
  Captured c;
  EXPECT_TRUE(c.session.NeedsMore("parse \"a red"));
  EXPECT_TRUE(c.session.NeedsMore("a red cube is left of a ball and"));
  EXPECT_TRUE(c.session.NeedsMore("parse the cube left of"));
  EXPECT_TRUE(c.session.NeedsMore("set the ball on"));
  EXPECT_FALSE(c.session.NeedsMore("a red cube is left of a ball"));
  EXPECT_FALSE(c.session.NeedsMore("a red cyliner and"));  // an error, not a continuation
  EXPECT_FALSE(c.session.NeedsMore("scene show"));
  EXPECT_FALSE(c.session.NeedsMore("set seed"));
  EXPECT_FALSE(c.session.NeedsMore("set"));  // the command, not an instruction
}

TEST(SessionTest, UtterancesRunWithoutACommand) {
  Captured c;
  // "set" starts both a command and an instruction: this line is the
  // instruction, which goes to the robot (there is none yet).
  EXPECT_FALSE(c.session.Run("set the ball on the cube").ok());
  EXPECT_EQ(c.err.back(), "error: utterance: there is no robot yet: \"robot reset\" sets up its table");
  ASSERT_TRUE(c.session.Run("set seed 4").ok());
  EXPECT_EQ(c.session.seed(), 4u);
  EXPECT_FALSE(c.session.Run("the cube is").ok());
  EXPECT_EQ(c.err.back().substr(0, 24), "error: utterance: column");
}

TEST(SessionTest, CompletesCommandNamesWordByWord) {
  Captured c;
  EXPECT_EQ(c.session.Complete("sc"), (std::vector<std::string>{"scene"}));
  EXPECT_EQ(c.session.Complete("scene s"), (std::vector<std::string>{"scene save", "scene settle", "scene show"}));
  EXPECT_EQ(c.session.Complete("sn"), (std::vector<std::string>{"snapshot"}));
  EXPECT_EQ(c.session.Complete("a red cy"), (std::vector<std::string>{"a red cyan", "a red cylinder", "a red cylinders"}));
  EXPECT_EQ(c.session.Complete("parse the cube be"), (std::vector<std::string>{"parse the cube behind", "parse the cube below", "parse the cube beneath", "parse the cube beside"}));
  EXPECT_TRUE(c.session.Complete("scene load t").empty()) << "file names are not words";
}

TEST(SessionTest, InterruptStopsALongCommandAndKeepsTheScene) {
  Captured c;
  ASSERT_TRUE(c.session.Run("scene generate --seed 1").ok());
  const Scene before = c.session.scene();
  std::atomic<bool> done{false};
  std::thread presser([&] {
    // Once the command (some 40 ms of simulation) has begun, as a press
    // before it is reported before it; then like a user holding Ctrl-C
    // until the command gives up.
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    while (!done) {
      Session::Interrupt();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const Status s = c.session.Run("scene settle --seconds 60");
  done = true;
  presser.join();
  EXPECT_EQ(s.code(), StatusCode::kInterrupted);
  EXPECT_EQ(c.err.back(), "error: scene settle: interrupted");
  EXPECT_EQ(c.session.scene(), before);
  EXPECT_TRUE(c.session.Run("scene show").ok()) << "the session goes on";
}

}  // namespace
}  // namespace els
