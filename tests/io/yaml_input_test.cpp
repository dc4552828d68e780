// The YAML layer under hostile input (issue 11): inputs that hung, crashed or were silently
// accepted by the former parser, and the bounds on nesting, aliases, key length and tags. Each
// must end in one InputError naming the source, the line and the key, and no message may echo
// more than a short piece of the input.
#include <gtest/gtest.h>

#include <string>

#include "input_error_check.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/model/error.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms {
namespace {

const std::string kSource = "bad.yaml";

// the message of the InputError that parse_model(text) throws ("" and a failure if none)
std::string model_error(const std::string& text) {
  try {
    parse_model(text, kSource);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::string paper_text() { return std::string(builtin_model_text("paper_uvms")); }

TEST(YamlInput, BadTagsFound_ByFuzzingEndAtOnce) {
  // inputs on which yaml-cpp 0.7's scanner never returned
  for (const char* text : {"!diame,!diameterre", "!a,!b", "!!,!!x: 1"}) {
    const std::string m = model_error(text);
    EXPECT_TRUE(m.starts_with("bad.yaml:1: ")) << m;
  }
}

TEST(YamlInput, TagsOutsideTheCoreSchemaAreRefused) {
  const test::Edited e = test::edit_text(paper_text(), "mass: 104.52", "mass: !custom 104.52");
  EXPECT_TRUE(test::throws_input_error([&] { parse_model(e.text, kSource); }, kSource,
                                       "vehicle.mass", e.line, "unsupported YAML tag '!custom'"));
  // the core schema's tags keep their meaning: !!str makes a number text
  const test::Edited s = test::edit_text(paper_text(), "mass: 104.52", "mass: !!str 104.52");
  EXPECT_TRUE(test::throws_input_error([&] { parse_model(s.text, kSource); }, kSource,
                                       "vehicle.mass", s.line, "got the string"));
  const test::Edited f = test::edit_text(paper_text(), "mass: 104.52", "mass: !!float 104.52");
  EXPECT_NO_THROW(parse_model(f.text, kSource));
  const test::Edited m = test::edit_text(paper_text(), "mass: 104.52", "mass: !!map 104.52");
  EXPECT_TRUE(test::throws_input_error([&] { parse_model(m.text, kSource); }, kSource,
                                       "vehicle.mass", m.line, "does not fit"));
}

TEST(YamlInput, DeepNestingIsRefusedWithItsKeyAndLine) {
  std::string text = "name: deep\nvehicle:\n  mass: ";
  for (int i = 0; i < 100; ++i) text += "[";
  for (int i = 0; i < 100; ++i) text += "]";
  text += "\n";
  const std::string m = model_error(text);
  EXPECT_TRUE(m.starts_with("bad.yaml:3: vehicle.mass")) << m;
  EXPECT_NE(m.find("nested deeper than 64"), std::string::npos) << m;

  // nesting by block maps, one per line
  std::string block = "name: deep\n";
  for (int i = 0; i < 80; ++i) block += std::string(2 * i, ' ') + "k" + std::to_string(i) + ":\n";
  const std::string b = model_error(block);
  EXPECT_NE(b.find("nested deeper than 64"), std::string::npos) << b;
  EXPECT_NE(b.find("k0.k1.k2."), std::string::npos) << b;
}

TEST(YamlInput, AliasesWorkAndTheirExpansionIsBounded) {
  // an alias stands for a copy of its anchor's value
  const test::Edited e = test::edit_text(paper_text(), "mass: 104.52", "mass: &m 104.52\n  m2: *m");
  const std::string m = model_error(e.text);  // m2 is no model key: the copy was read as a key
  EXPECT_NE(m.find("vehicle.m2: unknown key"), std::string::npos) << m;

  // an undefined alias
  EXPECT_NE(model_error("name: *nowhere\n").find("names no anchor"), std::string::npos);

  // the billion laughs: ten levels of ten aliases each
  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  const std::string l = model_error(laughs);
  EXPECT_NE(l.find("YAML nodes (aliases included): refused as too large"), std::string::npos) << l;
}

TEST(YamlInput, NoMessageEchoesALongInput) {
  // a 1 MB key (beyond libyaml's 1024 bytes of a simple key: a syntax error)
  const std::string m = model_error("name: x\n" + std::string(1 << 20, 'k') + ": 1\n");
  EXPECT_LT(m.size(), 400u) << m.substr(0, 400);
  // a 300-byte key: beyond ours
  const std::string k = model_error("name: x\n" + std::string(300, 'k') + ": 1\n");
  EXPECT_LT(k.size(), 400u) << k.substr(0, 400);
  EXPECT_NE(k.find("keys are at most 256 bytes"), std::string::npos) << k;
  // a 1 MB key from --set
  try {
    load_scenario("case1", {std::string(1 << 20, 'k') + "=1"});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 600u);
  }

  // a long value where a number belongs
  const test::Edited e =
      test::edit_text(paper_text(), "mass: 104.52", "mass: " + std::string(100000, '9') + "x");
  const std::string v = model_error(e.text);
  EXPECT_LT(v.size(), 400u);
  EXPECT_NE(v.find("(100001 bytes)"), std::string::npos) << v;

  // a file of another kind: its text is never quoted
  const std::string passwd =
      "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
  const std::string p = model_error(passwd);
  EXPECT_EQ(p.find("root:x"), std::string::npos) << p;
  EXPECT_EQ(p.find("daemon"), std::string::npos) << p;
  try {
    parse_scenario(passwd, kSource);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("root:x"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is this a scenario file?"), std::string::npos);
  }
}

TEST(YamlInput, ControlCharactersAndBadUtf8AreSyntaxErrors) {
  for (const std::string bad : {std::string("name: a\x01b\n"), std::string("name: \xff\xfe\n")}) {
    const std::string m = model_error(bad);
    EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
  }
}

TEST(YamlInput, NullSpellingsAreEmptyValues) {
  // every spelling of null is an empty value, which a required number refuses
  for (const char* null : {"~", "null", "Null", "NULL", ""}) {
    const test::Edited e =
        test::edit_text(paper_text(), "mass: 104.52", std::string("mass: ") + null);
    EXPECT_TRUE(test::throws_input_error([&] { parse_model(e.text, kSource); }, kSource,
                                         "vehicle.mass", e.line, "expected a number, got nothing"))
        << null;
  }
  // quoted, the same spelling is text
  const test::Edited q = test::edit_text(paper_text(), "mass: 104.52", "mass: 'null'");
  EXPECT_TRUE(test::throws_input_error([&] { parse_model(q.text, kSource); }, kSource,
                                       "vehicle.mass", q.line, "got the string \"null\""));
}

}  // namespace
}  // namespace uvms
