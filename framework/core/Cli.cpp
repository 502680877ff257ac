#include "Cli.h"

#include <charconv>
#include <cstdio>
#include <limits>
#include <sstream>

#include "Error.h"

namespace ghost {

namespace {

template <typename T>
T parseNumber(const std::string& option, const std::string& text, const char* expected) {
    T value{};
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range && ptr == end)
        fail("option ", option, ": '", text, "' is out of range (expected ", expected, " of at most ",
             std::numeric_limits<T>::max(), ")");
    if (ec != std::errc() || ptr != end || text.empty())
        fail("option ", option, ": expected ", expected, ", got '", text, "'");
    return value;
}

}  // namespace

Cli::Cli(std::string program, std::string description)
    : mProgram(std::move(program)), mDescription(std::move(description)) {}

Cli::Opt& Cli::add(const std::string& name, const std::string& metavar, const std::string& help, bool isFlag) {
    mOpts.push_back(Opt{name, metavar, help, isFlag, false, {}});
    return mOpts.back();
}

Cli& Cli::flag(const std::string& name, bool& target, const std::string& help) {
    add(name, "", help, true).set = [&target](const std::string&) { target = true; };
    return *this;
}
Cli& Cli::option(const std::string& name, std::string& target, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, false).set = [&target](const std::string& v) { target = v; };
    return *this;
}
Cli& Cli::option(const std::string& name, int& target, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, false).set = [&target, name](const std::string& v) {
        target = parseNumber<int>(name, v, "an integer");
    };
    return *this;
}
Cli& Cli::option(const std::string& name, uint32_t& target, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, false).set = [&target, name](const std::string& v) {
        target = parseNumber<uint32_t>(name, v, "a non-negative integer");
    };
    return *this;
}
Cli& Cli::option(const std::string& name, uint64_t& target, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, false).set = [&target, name](const std::string& v) {
        target = parseNumber<uint64_t>(name, v, "a non-negative integer");
    };
    return *this;
}
Cli& Cli::positive() {
    Opt& o = mOpts.back();
    o.set = [inner = std::move(o.set), name = o.name](const std::string& v) {
        const uint64_t n = parseNumber<uint64_t>(name, v, "a positive integer");
        if (n == 0) fail("option ", name, ": expected a positive integer, got '", v, "'");
        inner(v);
    };
    return *this;
}
Cli& Cli::option(const std::string& name, float& target, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, false).set = [&target, name](const std::string& v) {
        target = parseNumber<float>(name, v, "a number");
    };
    return *this;
}
Cli& Cli::option(const std::string& name, Resolution& target, const std::string& metavar, const std::string& help) {
    add(name, metavar, help, false).set = [&target, name](const std::string& v) { target = parseResolution(name, v); };
    return *this;
}
Cli& Cli::option(const std::string& name, std::vector<std::string>& target, const std::string& metavar,
                 const std::string& help) {
    add(name, metavar, help, false).set = [&target](const std::string& v) { target.push_back(v); };
    return *this;
}

Resolution Cli::parseResolution(const std::string& option, const std::string& text) {
    auto x = text.find('x');
    if (x == std::string::npos) fail("option ", option, ": expected WIDTHxHEIGHT (e.g. 64x64), got '", text, "'");
    Resolution r;
    r.width = parseNumber<uint32_t>(option, text.substr(0, x), "WIDTHxHEIGHT with positive integers");
    r.height = parseNumber<uint32_t>(option, text.substr(x + 1), "WIDTHxHEIGHT with positive integers");
    if (r.width == 0 || r.height == 0 || r.width > 16384 || r.height > 16384)
        fail("option ", option, ": resolution must be between 1x1 and 16384x16384, got '", text, "'");
    return r;
}

Cli& Cli::positional(std::vector<std::string>& target, const std::string& metavar, const std::string& help) {
    mPositional = &target;
    mPositionalMetavar = metavar;
    mPositionalHelp = help;
    return *this;
}

bool Cli::parse(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::fputs(usage().c_str(), stdout);
            return false;
        }
        std::string value;
        bool hasInlineValue = false;
        if (auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
            value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
            hasInlineValue = true;
        }
        if (mPositional && !arg.empty() && arg[0] != '-') {
            mPositional->push_back(arg);
            continue;
        }
        Opt* opt = nullptr;
        for (auto& o : mOpts)
            if (o.name == arg) opt = &o;
        if (!opt && !arg.empty() && arg[0] != '-')
            fail("unexpected argument '", arg, "' (options start with --; see ", mProgram, " --help)");
        if (!opt) fail("unknown option '", arg, "' (see ", mProgram, " --help)");
        if (opt->isFlag) {
            if (hasInlineValue) fail("option ", arg, " takes no value");
        } else if (!hasInlineValue) {
            if (i + 1 >= argc) fail("option ", arg, ": expected a value (", opt->metavar, ")");
            value = argv[++i];
        }
        opt->set(value);
        opt->given = true;
    }
    return true;
}

bool Cli::given(const std::string& name) const {
    for (const auto& o : mOpts)
        if (o.name == name) return o.given;
    return false;
}

std::string Cli::usage() const {
    std::ostringstream os;
    os << "usage: " << mProgram << " [options]" << (mPositional ? " " + mPositionalMetavar + " ..." : "") << "\n"
       << mDescription << "\n\n";
    if (mPositional) os << "  " << mPositionalMetavar << " ...  " << mPositionalHelp << "\n\n";
    os << "options:\n";
    auto line = [&os](const std::string& left, const std::string& help) {
        os << left;
        for (size_t n = left.size(); n < 28; ++n) os << ' ';
        os << ' ' << help << '\n';
    };
    for (const auto& o : mOpts) line("  " + o.name + (o.metavar.empty() ? "" : " " + o.metavar), o.help);
    line("  --help", "print this help");
    return os.str();
}

}  // namespace ghost
