#include "gpio/quadrature_decoder.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace hatchlight::gpio {
namespace {

std::vector<int> feed(QuadratureDecoder& decoder, const std::vector<QuadratureState>& states) {
  std::vector<int> steps;
  for (const QuadratureState state : states) steps.push_back(decoder.update(state));
  return steps;
}

QuadratureDecoder decoder_for(int k, QuadratureState rest = 0b11) {
  return QuadratureDecoder(QuadratureConfig{k, rest}, rest);
}

TEST(QuadratureDecoder, AChangingFirstFromRestIsOneForwardDetentAtK4) {
  auto decoder = decoder_for(4);
  // A falls first (11 -> 01), then B, A, B: back at rest.
  EXPECT_EQ(feed(decoder, {0b01, 0b00, 0b10, 0b11}), (std::vector<int>{0, 0, 0, +1}));
}

TEST(QuadratureDecoder, BChangingFirstIsOneBackwardDetentAtK4) {
  auto decoder = decoder_for(4);
  EXPECT_EQ(feed(decoder, {0b10, 0b00, 0b01, 0b11}), (std::vector<int>{0, 0, 0, -1}));
}

TEST(QuadratureDecoder, BounceOnAAtRestCancels) {
  auto decoder = decoder_for(4);
  EXPECT_EQ(feed(decoder, {0b01, 0b11, 0b01, 0b11, 0b01, 0b11}), (std::vector<int>(6, 0)));
}

TEST(QuadratureDecoder, HalfTurnAndBackEmitsNothing) {
  auto decoder = decoder_for(4);
  EXPECT_EQ(feed(decoder, {0b01, 0b00, 0b01, 0b11}), (std::vector<int>(4, 0)));
}

TEST(QuadratureDecoder, RepeatedStateIsNoTransition) {
  auto decoder = decoder_for(4);
  EXPECT_EQ(feed(decoder, {0b01, 0b01, 0b00, 0b00, 0b10, 0b11, 0b11}),
            (std::vector<int>{0, 0, 0, 0, 0, 1, 0}));
}

TEST(QuadratureDecoder, DoubleTransitionResynchronisesWithoutEmitting) {
  auto decoder = decoder_for(4);
  // 01 -> 10 changes both bits: that detent is given up ...
  EXPECT_EQ(feed(decoder, {0b01, 0b10, 0b11}), (std::vector<int>{0, 0, 0}));
  // ... and the next one counts again.
  EXPECT_EQ(feed(decoder, {0b01, 0b00, 0b10, 0b11}), (std::vector<int>{0, 0, 0, +1}));
  // A double transition straight into rest emits nothing either.
  EXPECT_EQ(feed(decoder, {0b01, 0b00, 0b11}), (std::vector<int>{0, 0, 0}));
}

TEST(QuadratureDecoder, K2HasDetentsAt00And11) {
  auto decoder = decoder_for(2);
  EXPECT_EQ(feed(decoder, {0b01, 0b00, 0b10, 0b11}), (std::vector<int>{0, +1, 0, +1}));
  EXPECT_EQ(feed(decoder, {0b10, 0b00, 0b01, 0b11}), (std::vector<int>{0, -1, 0, -1}));
}

TEST(QuadratureDecoder, K1CountsEveryValidTransition) {
  auto decoder = decoder_for(1);
  EXPECT_EQ(feed(decoder, {0b01, 0b00, 0b10, 0b11, 0b10, 0b01}),
            (std::vector<int>{+1, +1, +1, +1, -1, 0}));
}

TEST(QuadratureDecoder, RestStateIsConfigurable) {
  // An encoder resting at 00: A rising first from rest is forward.
  auto decoder = decoder_for(4, 0b00);
  EXPECT_EQ(feed(decoder, {0b10, 0b11, 0b01, 0b00}), (std::vector<int>{0, 0, 0, +1}));
}

TEST(QuadratureDecoder, RejectsUnsupportedConfig) {
  EXPECT_THROW(QuadratureDecoder(QuadratureConfig{3, 0b11}, 0b11), std::invalid_argument);
  EXPECT_THROW(QuadratureDecoder(QuadratureConfig{4, 0b100}, 0b11), std::invalid_argument);
}

}  // namespace
}  // namespace hatchlight::gpio
