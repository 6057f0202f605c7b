// The project's GLSL lexer (core/glsl_lexer.h): token kinds and positions, comments,
// preprocessor directives, and that any bytes lex to an end.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "core/glsl_lexer.h"

using namespace sc::glsl;

namespace {

std::vector<std::string> texts(const LexedText& l, bool with_directives = true) {
  std::vector<std::string> out;
  for (const Token& t : l.tokens)
    if (with_directives || !t.directive) out.push_back(t.text);
  return out;
}

TEST(GlslLexer, TokensWithLinesAndColumns) {
  LexedText l = lex("void main()\n{\n\tx += 1.5e-3;\n}\n");
  ASSERT_EQ(l.tokens.size(), 10u);
  EXPECT_EQ(l.tokens[0].text, "void");
  EXPECT_EQ(l.tokens[0].kind, TokenKind::identifier);
  EXPECT_EQ(l.tokens[1].line, 1);
  EXPECT_EQ(l.tokens[1].column, 6);
  const Token& plus = l.tokens[6];
  EXPECT_EQ(plus.text, "+=");
  EXPECT_EQ(plus.kind, TokenKind::punct);
  EXPECT_EQ(plus.line, 3);
  EXPECT_EQ(plus.column, 4);  // a tab is one column
  EXPECT_EQ(l.tokens[7].text, "1.5e-3");
  EXPECT_EQ(l.tokens[7].kind, TokenKind::number);
}

TEST(GlslLexer, OperatorsAreLongestMatch) {
  EXPECT_EQ(texts(lex("a<<=b>>c^^d++--e")), (std::vector<std::string>{"a", "<<=", "b", ">>", "c", "^^", "d", "++", "--", "e"}));
  EXPECT_EQ(texts(lex("x=-1")), (std::vector<std::string>{"x", "=", "-", "1"}));
}

TEST(GlslLexer, PreprocessingNumbers) {
  EXPECT_EQ(texts(lex("1 .5 1.0f 2u 0x1F 1e5 1e+5 2.0lf 1e 3.x")),
            (std::vector<std::string>{"1", ".5", "1.0f", "2u", "0x1F", "1e5", "1e+5", "2.0lf", "1e", "3.x"}));
  EXPECT_EQ(texts(lex("1_0")), (std::vector<std::string>{"1", "_0"}));  // GLSL numbers have no '_'
}

TEST(GlslLexer, CommentsAreKeptApart) {
  LexedText l = lex("a // one\n/* two\nlines */ b /*/ c */\n");
  EXPECT_EQ(texts(l), (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(l.comments.size(), 3u);
  EXPECT_EQ(l.comments[0].text, " one");
  EXPECT_FALSE(l.comments[0].block);
  EXPECT_EQ(l.comments[1].text, " two\nlines ");
  EXPECT_EQ(l.comments[1].line, 2);
  EXPECT_EQ(l.comments[1].end_line, 3);
  EXPECT_TRUE(l.comments[1].block);
  EXPECT_EQ(l.comments[2].text, "/ c ");  // "/*/" opens a comment; its '*' does not also close it
  EXPECT_EQ(l.tokens[1].line, 3);
  EXPECT_EQ(l.tokens[1].column, 10);
}

TEST(GlslLexer, DirectivesAndVersion) {
  LexedText l = lex("#version 330 core\n  # define TWO \\\n  2\nfloat x = TWO; # not a directive\n#include \"a.glsl\"\n#include <b.glsl>\n");
  ASSERT_EQ(l.directives.size(), 4u);
  EXPECT_EQ(l.directives[0].name, "version");
  EXPECT_EQ(l.directives[1].name, "define");
  EXPECT_EQ(l.directives[1].line, 2);
  EXPECT_EQ(l.directives[1].end_line, 3);  // continued by the backslash
  EXPECT_EQ(directive_arguments(l, l.directives[1]), "TWO 2");
  EXPECT_EQ(l.directives[2].name, "include");
  const Token& header = l.tokens[l.directives[2].first + 2];
  EXPECT_EQ(header.kind, TokenKind::header);
  EXPECT_EQ(header.text, "\"a.glsl\"");
  EXPECT_EQ(header.column, 10);
  EXPECT_EQ(l.tokens[l.directives[3].first + 2].text, "<b.glsl>");
  // Tokens outside directives: the '#' in the middle of a line is punctuation.
  EXPECT_EQ(texts(l, false), (std::vector<std::string>{"float", "x", "=", "TWO", ";", "#", "not", "a", "directive"}));
  VersionDirective v = find_version(l);
  EXPECT_EQ(v.number, 330);
  EXPECT_EQ(v.profile, "core");
  EXPECT_EQ(v.line, 1);
  EXPECT_EQ(find_version(lex("void main() {}\n")).number, 0);
}

TEST(GlslLexer, CommentedOutIncludeIsNoDirective) {
  LexedText l = lex("/* #include \"x.glsl\" */\n// #include \"y.glsl\"\n/*\n#include \"z.glsl\"\n*/\n");
  EXPECT_TRUE(l.directives.empty());
  EXPECT_TRUE(l.tokens.empty());
  // A comment before the '#' does not make it less of a directive.
  EXPECT_EQ(lex("/* c */ #define X 1\n").directives.size(), 1u);
}

TEST(GlslLexer, OddBytesAndUnterminatedThings) {
  std::string s = std::string("a $ \"b\\\n") + '\0' + "\xff\xfe /* never closed";
  LexedText l = lex(s);
  EXPECT_EQ(l.tokens[0].text, "a");
  EXPECT_EQ(l.tokens[1].kind, TokenKind::other);
  EXPECT_EQ(l.tokens[1].text, "$");
  ASSERT_EQ(l.comments.size(), 1u);
  EXPECT_EQ(l.comments[0].text, " never closed");
  EXPECT_EQ(l.comments[0].end, s.size());
}

TEST(GlslLexer, AnyBytesLexToTheEndWithConsistentOffsets) {
  std::mt19937 rng(7);
  const std::string alphabet = "ab_1.e+-/*#\n\r\t \\\"<>{}();,=x";
  for (int round = 0; round < 200; ++round) {
    std::string s;
    size_t n = rng() % 400;
    for (size_t i = 0; i < n; ++i)
      s += round % 2 ? static_cast<char>(rng() % 256) : alphabet[rng() % alphabet.size()];
    LexedText l = lex(s);
    size_t last = 0;
    for (const Token& t : l.tokens) {
      ASSERT_LE(t.end, s.size());
      ASSERT_LT(t.begin, t.end);
      ASSERT_GE(t.begin, last);
      ASSERT_EQ(s.substr(t.begin, t.end - t.begin), t.text);
      ASSERT_GE(t.line, 1);
      ASSERT_GE(t.column, 1);
      last = t.end;
    }
    for (const Directive& d : l.directives) {
      ASSERT_LE(d.first, d.last);
      ASSERT_LE(d.last, l.tokens.size());
      ASSERT_EQ(l.tokens[d.first].text, "#");
    }
  }
}

}  // namespace
