#include <gtest/gtest.h>

#include "core/Cli.h"
#include "core/Error.h"

using namespace ghost;

namespace {
bool run(Cli& cli, std::vector<const char*> args) {
    args.insert(args.begin(), "prog");
    return cli.parse(static_cast<int>(args.size()), args.data());
}
}  // namespace

TEST(Cli, ParsesEveryKind) {
    bool v = false;
    int frames = 1;
    float exposure = 0.f;
    std::string out;
    Resolution res;
    std::vector<std::string> graphs;
    Cli cli("prog", "test");
    cli.flag("--validation", v, "")
        .option("--frames", frames, "N", "")
        .option("--exposure", exposure, "E", "")
        .option("--out", out, "DIR", "")
        .option("--res", res, "WxH", "")
        .option("--graph", graphs, "FILE", "");
    ASSERT_TRUE(run(cli, {"--validation", "--frames", "12", "--exposure=-1.5", "--out", "x/y", "--res", "64x32",
                          "--graph", "a.json", "--graph", "b.json"}));
    EXPECT_TRUE(v);
    EXPECT_EQ(frames, 12);
    EXPECT_FLOAT_EQ(exposure, -1.5f);
    EXPECT_EQ(out, "x/y");
    EXPECT_EQ(res.width, 64u);
    EXPECT_EQ(res.height, 32u);
    EXPECT_EQ(graphs, (std::vector<std::string>{"a.json", "b.json"}));
    EXPECT_TRUE(cli.given("--frames"));
}

TEST(Cli, BadInputNamesTheOption) {
    int frames = 0;
    Resolution res;
    Cli cli("prog", "test");
    cli.option("--frames", frames, "N", "").option("--res", res, "WxH", "");
    try {
        run(cli, {"--frames", "12x"});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("12x"), std::string::npos) << e.what();
    }
    EXPECT_THROW(run(cli, {"--res", "64"}), Error);
    EXPECT_THROW(run(cli, {"--res", "0x4"}), Error);
    EXPECT_THROW(run(cli, {"--frames"}), Error);
    try {
        run(cli, {"--nope"});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown option '--nope'"), std::string::npos) << e.what();
        // The program's main prefixes its name; the message must not repeat it.
        EXPECT_EQ(std::string(e.what()).rfind("prog:", 0), std::string::npos) << e.what();
    }
    // A number beyond the type's range is "out of range", not "expected an integer".
    uint32_t count = 0;
    float scale = 0;
    Cli big("prog", "test");
    big.option("--count", count, "N", "").option("--scale", scale, "X", "");
    for (const auto& [args, text] : {std::pair<std::vector<const char*>, const char*>{{"--count", "99999999999999999999"},
                                                                                     "'99999999999999999999' is out of range"},
                                     {{"--scale", "1e400"}, "'1e400' is out of range"}}) {
        try {
            run(big, args);
            ADD_FAILURE() << "expected an error for " << args[1];
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    }
}

TEST(Cli, PositionalArgumentsAreCollectedWhereDeclared) {
    std::string out;
    std::vector<std::string> inputs;
    Cli cli("prog", "test");
    cli.option("--out", out, "FILE", "").positional(inputs, "INPUT", "files");
    run(cli, {"a.exr", "--out", "m.exr", "b.exr"});
    EXPECT_EQ(inputs, (std::vector<std::string>{"a.exr", "b.exr"}));
    EXPECT_EQ(out, "m.exr");
    EXPECT_NE(cli.usage().find("usage: prog [options] INPUT ..."), std::string::npos) << cli.usage();
    // Without a positional declaration a bare word is an error that says what options look like.
    Cli strict("prog", "test");
    strict.option("--out", out, "FILE", "");
    try {
        run(strict, {"stray"});
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unexpected argument 'stray' (options start with --"), std::string::npos)
            << e.what();
    }
}
