#pragma once
// The one table of vgr-operator's options: the parser (CommandLine.cpp), --help and the man page
// (--help-man, written at build time into vgr-operator.1) are all made from it, so an option
// cannot be parsed without being documented, nor documented differently in two places.

#include <QCommandLineOption>

#include <span>
#include <string>
#include <string_view>

namespace vgr::app {

struct OptionSpec {
    const char* name;         // without the dashes
    const char* valueName;    // nullptr: a switch without a value
    const char* description;  // English; translated for --help (context "CommandLine")
    const char* section;      // where the man page lists it
};

std::span<const OptionSpec> commandLineOptions();
// The entry of `name`; the program aborts on a name the table does not hold (a coding error).
const OptionSpec& commandLineOption(std::string_view name);
QCommandLineOption toQtOption(const OptionSpec& spec);
QString applicationDescription();

// The man page, roff (man(7)), from the table, with the exit codes and the files.
std::string manPage(const std::string& version);

}  // namespace vgr::app
