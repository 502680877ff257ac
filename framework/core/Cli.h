// Cli: the one command-line parser of every program. Options are declared with a target variable and help text;
// parse() fills them and throws ghost::Error naming the option and what was expected on bad input.
//
//   Cli cli("ghost-render", "Renders a graph on a scene, headless.");
//   cli.option("--frames", frames, "N", "frames to render");
//   cli.flag("--validation", validation, "enable Vulkan validation layers");
//   if (!cli.parse(argc, argv)) return 0;   // --help was printed
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ghost {

struct Resolution {
    uint32_t width = 0;
    uint32_t height = 0;
};

class Cli {
public:
    Cli(std::string program, std::string description);

    Cli& flag(const std::string& name, bool& target, const std::string& help);
    Cli& option(const std::string& name, std::string& target, const std::string& metavar, const std::string& help);
    Cli& option(const std::string& name, int& target, const std::string& metavar, const std::string& help);
    Cli& option(const std::string& name, uint32_t& target, const std::string& metavar, const std::string& help);
    Cli& option(const std::string& name, uint64_t& target, const std::string& metavar, const std::string& help);
    Cli& option(const std::string& name, float& target, const std::string& metavar, const std::string& help);
    Cli& option(const std::string& name, Resolution& target, const std::string& metavar, const std::string& help);
    // Repeatable: each occurrence appends.
    Cli& option(const std::string& name, std::vector<std::string>& target, const std::string& metavar,
                const std::string& help);

    // The option declared last (an integer) must be at least 1: "expected a positive integer" for 0 and for -1 alike.
    Cli& positive();

    // Arguments that are not options (e.g. input files), in order. Without it such an argument is an error.
    Cli& positional(std::vector<std::string>& target, const std::string& metavar, const std::string& help);

    // Returns false when --help was given (usage printed to stdout). Throws ghost::Error on bad input.
    bool parse(int argc, const char* const* argv);
    // Whether an option was given on the command line (after parse).
    bool given(const std::string& name) const;
    std::string usage() const;

    static Resolution parseResolution(const std::string& option, const std::string& text);

private:
    struct Opt {
        std::string name, metavar, help;
        bool isFlag = false;
        bool given = false;
        std::function<void(const std::string&)> set;
    };
    Opt& add(const std::string& name, const std::string& metavar, const std::string& help, bool isFlag);
    std::string mProgram, mDescription;
    std::vector<Opt> mOpts;
    std::vector<std::string>* mPositional = nullptr;
    std::string mPositionalMetavar, mPositionalHelp;
};

}  // namespace ghost
