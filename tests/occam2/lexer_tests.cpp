// The lexer: literals in every occam form, comments, continuation lines, #INCLUDE.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/occam2/support.hpp"

using namespace occam2_test;

namespace {
std::vector<Line> lexed(const std::string& text) {
  FileSet files;
  const int f = files.add("t.occ", text);
  return lex(files, f);
}
}  // namespace

TEST_CASE("decimal and hexadecimal literals carry their values") {
  const auto lines = lexed("x := 42 + #FF\n");
  REQUIRE(lines.size() == 1);
  const auto& t = lines[0].tokens;
  REQUIRE(t.size() == 5);
  CHECK(t[2].kind == TokenKind::Integer);
  CHECK(t[2].value == 42);
  CHECK(t[4].value == 255);
  CHECK(t[4].text == "#FF");
}

TEST_CASE("character literals decode occam's escapes") {
  const auto lines = lexed("x := 'a' '*n' '*c' '*t' '*s' '**' '*'' '*#41'\n");
  const auto& t = lines[0].tokens;
  REQUIRE(t.size() == 10);
  const std::uint64_t want[] = {'a', '\n', '\r', '\t', ' ', '*', '\'', 0x41};
  for (int i = 0; i < 8; ++i) {
    CHECK(t[static_cast<std::size_t>(i + 2)].kind == TokenKind::Byte);
    CHECK(t[static_cast<std::size_t>(i + 2)].value == want[i]);
  }
}

TEST_CASE("strings decode *n *c *t *s *\" *' ** escapes") {
  const auto lines = lexed("s := \"a*nb*c*t*s*\"*'**\"\n");
  const auto& t = lines[0].tokens;
  REQUIRE(t.size() == 3);
  CHECK(t[2].kind == TokenKind::String);
  CHECK(t[2].text == std::string("a\nb\r\t \"'*"));
}

TEST_CASE("reals keep their spelling, with or without an exponent") {
  const auto lines = lexed("x := 2.5 1.0E+3 3.25E-2\n");
  const auto& t = lines[0].tokens;
  REQUIRE(t.size() == 5);
  CHECK(t[2].kind == TokenKind::Real);
  CHECK(t[2].text == "2.5");
  CHECK(t[3].text == "1.0E+3");
  CHECK(t[4].text == "3.25E-2");
}

TEST_CASE("comments and blank lines make no lines, names may hold dots") {
  const auto lines = lexed("-- a comment\n\n  out.string -- after\n");
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].indent == 2);
  REQUIRE(lines[0].tokens.size() == 1);
  CHECK(lines[0].tokens[0].kind == TokenKind::Name);
  CHECK(lines[0].tokens[0].text == "out.string");
}

TEST_CASE("a line ending in an operator, a comma or := continues on the next") {
  const auto lines = lexed("x := a +\n       b\ny, z :=\n  1,\n  2\n");
  REQUIRE(lines.size() == 2);
  CHECK(lines[0].tokens.size() == 5);
  CHECK(lines[0].tokens[4].pos.line == 2);  // b keeps its own position
  CHECK(lines[0].tokens[4].pos.column == 8);
  CHECK(lines[1].tokens.size() == 7);
}

TEST_CASE("keywords are upper case, lower case words are names") {
  const auto lines = lexed("SEQ seq\n");
  CHECK(lines[0].tokens[0].kind == TokenKind::Keyword);
  CHECK(lines[0].tokens[1].kind == TokenKind::Name);
}

TEST_CASE("#INCLUDE splices a file, found beside the includer, at the directive's indentation") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "occam2_include_test";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "defs.inc") << "VAL INT n IS 3:\n";
    std::ofstream(dir / "main.occ") << "PROC p ()\n  #INCLUDE \"defs.inc\"\n  SKIP\n:\n";
  }
  FileSet files;
  const int root = files.load((dir / "main.occ").string(), Position{});
  const auto lines = lex(files, root);
  REQUIRE(lines.size() == 4);
  CHECK(lines[1].indent == 2);
  CHECK(lines[1].tokens[0].pos.file == 1);
  CHECK(files.file(1).path == (dir / "defs.inc").lexically_normal().string());
  fs::remove_all(dir);
}
