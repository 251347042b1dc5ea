#pragma once
//! \file messages.h
//! What the `tuft` command line prints about files and failures: one line each, printable
//! characters only (docs/cli.md, "Exit status and errors").

#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace tuft::cli {

//! `text` with everything a terminal could take for a command written as an escape: C0
//! controls and DEL as \n, \r, \t, \e or \xNN; bytes that are not UTF-8 as \xNN; the C1
//! controls and the bidirectional overrides and isolates (U+202A..U+202E, U+2066..U+2069),
//! which reorder what follows them, as \u{NNNN}. Printable UTF-8 (accents, CJK) is kept.
//! Names and paths come from project files and the command line: every message and every
//! "wrote ..." line goes through this.
std::string printable(std::string_view text);

//! The most bytes of a command-line argument a message repeats whole: the value of an option
//! that is not a file (a number, a size, a choice) and a word the command line does not
//! expect; and a path, up to the longest the system takes (PATH_MAX). Beyond its limit an
//! argument is repeated as its first kMaxEchoedValue bytes (a longer path names no file).
constexpr std::size_t kMaxEchoedValue = 40;
constexpr std::size_t kMaxEchoedPath = 4096;

//! `text` cut to its first `limit` bytes (whole UTF-8 characters), then "..." and its length:
//! "1111111111111111111111111111111111111111... (100000 bytes)". Shorter text is unchanged.
std::string shortened(std::string_view text, std::size_t limit);

//! A command-line argument and the most of it a message may repeat.
struct EchoedArgument {
  std::string text;
  std::size_t limit = kMaxEchoedPath;
};

//! `message` with every occurrence of an argument longer than its limit replaced by
//! shortened(argument, kMaxEchoedValue) (the longest arguments first), so that a value of
//! 100 000 characters makes a message of one readable line, not 100 000 characters.
std::string withShortenedArguments(std::string message,
                                   const std::vector<EchoedArgument>& arguments);

//! The one-line message for an exception that is no tuft::Error (the library's own messages
//! name the file and the reason themselves): out of memory (std::bad_alloc, and the
//! std::length_error of a container asked for more elements than it can hold) or a thread
//! that could not be started (std::system_error: the system's reason) say so; anything else
//! is "an internal error", never the exception's raw text ("vector::_M_default_append").
//! "<file>: cannot <command> it: <reason>", `file` being what the command was working on.
std::string describeUnexpected(const std::exception& error, const std::string& file,
                               const std::string& command);

} // namespace tuft::cli
