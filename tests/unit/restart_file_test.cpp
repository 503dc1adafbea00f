// The solver's state snapshot (Simulation::save_state / restore_state) and the restart file
// around it: a restored simulation steps on bit for bit as the one saved; a file of another
// case, another format version, a damaged or truncated one is refused with the reason.
#include <gtest/gtest.h>

#include <string>

#include "solver/restart_file.h"
#include "solver/simulation.h"

using namespace overtop::solver;

namespace {

// A small dam break in a box (WCSPH Verlet or symplectic, or ISPH), a few hundred particles.
CaseSpec small_case(SchemeKind scheme, IntegratorKind integrator) {
  CaseSpec spec;
  spec.dr0 = 0.02;
  spec.duration = 1.0;
  spec.domain = {Vec2(-0.1, -0.1), Vec2(1.1, 0.6)};
  spec.walls.push_back({{Vec2(0.0, 0.5), Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 0.5)}, 0});
  spec.fluid.push_back({Box{Vec2(0.0, 0.0), Vec2(0.3, 0.3)}, {}});
  spec.solver.scheme = scheme;
  spec.solver.integrator = integrator;
  ProbeSpec gate;
  gate.name = "gate";
  gate.type = ProbeType::OvertoppingGate;
  gate.x = 0.35;
  spec.probes.push_back(gate);
  return spec;
}

void expect_continues_identically(const CaseSpec& spec) {
  Simulation a(spec);
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(a.step().ok());
  const std::string saved = a.save_state();
  Simulation b(spec);
  b.restore_state(saved);
  EXPECT_EQ(a.state_digest(), b.state_digest());
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(b.step().ok());
  }
  EXPECT_EQ(a.state_digest(), b.state_digest());
  EXPECT_EQ(a.state().step, b.state().step);
  EXPECT_EQ(a.sample_probes(), b.sample_probes());
  // And a fresh run that did not stop is a different state (the digest sees the steps).
  Simulation c(spec);
  EXPECT_NE(c.state_digest(), a.state_digest());
}

}  // namespace

TEST(RestartFile, WcsphSymplecticContinuesBitForBit) {
  expect_continues_identically(small_case(SchemeKind::Wcsph, IntegratorKind::Symplectic));
}
TEST(RestartFile, WcsphVerletContinuesBitForBit) {
  expect_continues_identically(small_case(SchemeKind::Wcsph, IntegratorKind::Verlet));
}
TEST(RestartFile, IsphContinuesBitForBit) {
  expect_continues_identically(small_case(SchemeKind::Isph, IntegratorKind::Symplectic));
}

TEST(RestartFile, RoundTripsAndRefusesWhatDoesNotFit) {
  const std::string file = encode_restart(42, "solver bytes", "app bytes");
  const RestartContents c = decode_restart(file, 42);
  EXPECT_EQ(c.solver_state, "solver bytes");
  EXPECT_EQ(c.app_state, "app bytes");
  auto refused = [](const std::string& bytes, std::uint64_t hash, const std::string& reason) {
    try {
      decode_restart(bytes, hash);
      ADD_FAILURE() << "accepted; expected: " << reason;
    } catch (const RestartError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  refused(file, 43, "another preset");
  for (std::size_t cut : {std::size_t{0}, std::size_t{10}, std::size_t{20}, file.size() / 2, file.size() - 1})
    refused(file.substr(0, cut), 42, cut < 16 ? "not an Overtop restart file" : "");
  for (std::size_t at : {std::size_t{40}, file.size() / 2, file.size() - 3}) {
    std::string bad = file;
    bad[at] ^= 0x01;
    refused(bad, 42, "damaged");
  }
  std::string other_version = file;
  other_version[16] = static_cast<char>(kRestartFormatVersion + 1);
  refused(other_version, 42, "format version");
  refused("plain text, no header at all", 42, "not an Overtop restart file");
}

TEST(RestartFile, StateOfAnotherCaseIsRefused) {
  Simulation wcsph(small_case(SchemeKind::Wcsph, IntegratorKind::Symplectic));
  ASSERT_TRUE(wcsph.step().ok());
  Simulation isph(small_case(SchemeKind::Isph, IntegratorKind::Symplectic));
  EXPECT_THROW(isph.restore_state(wcsph.save_state()), RestartError);
  CaseSpec no_probe = small_case(SchemeKind::Wcsph, IntegratorKind::Symplectic);
  no_probe.probes.clear();
  Simulation fewer(no_probe);
  EXPECT_THROW(fewer.restore_state(wcsph.save_state()), RestartError);
  const std::string saved = wcsph.save_state();
  for (std::size_t cut : {std::size_t{3}, saved.size() / 3, saved.size() - 2}) {
    Simulation again(small_case(SchemeKind::Wcsph, IntegratorKind::Symplectic));
    EXPECT_THROW(again.restore_state(saved.substr(0, cut)), RestartError) << cut;
  }
}

TEST(RestartFile, DigestOnlyWriterHashesWhatAWriterWouldHold) {
  // summary.json's state_fnv1a64 is hashed as it is written; it must be the FNV-1a of the bytes
  // a byte-keeping writer holds, so that digests of earlier runs still compare.
  StateWriter bytes, digest = StateWriter::digest_only();
  for (StateWriter* w : {&bytes, &digest}) {
    w->put_tag("TEST");
    w->put(3.25);
    w->put_vector(std::vector<Vec2>{Vec2(1, 2), Vec2(-3, 4.5)});
    w->put_string("abc");
  }
  EXPECT_TRUE(digest.bytes().empty());
  EXPECT_EQ(digest.digest(), fnv1a_64(bytes.bytes()));
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cull);  // the published FNV-1a 64 test vector
}

TEST(RestartFile, SizeOnlyWriterCountsWhatAWriterWouldHold) {
  // Simulation::save_state sizes its buffer by this count; a short count would regrow it.
  StateWriter bytes, size = StateWriter::size_only();
  for (StateWriter* w : {&bytes, &size}) {
    w->put_tag("TEST");
    w->put_vector(std::vector<Vec2>{Vec2(1, 2), Vec2(-3, 4.5)});
    w->put_string("abc");
    w->put_raw("raw");
  }
  EXPECT_TRUE(size.bytes().empty());
  EXPECT_EQ(size.size(), bytes.bytes().size());
  EXPECT_EQ(size.size(), 4u + 8u + 32u + 8u + 3u + 3u);
}
