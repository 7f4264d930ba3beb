#pragma once
// A body's motion as seen from a frame of reference that translates with
// another motion (DESIGN.md, frames of reference: the flow may be solved in
// a frame moving with one body). Positions and velocities become relative
// to the frame; attitudes and angular velocities are unchanged, since the
// frame does not rotate. Grids of a free body in such a frame move by this.

#include <memory>

#include "bodies/PrescribedMotion.hpp"

namespace oversea {

/// `body`'s states less the translation of `frame` since t = 0.
class FrameRelativeMotion : public PrescribedMotion {
 public:
  /// Neither may be null.
  FrameRelativeMotion(std::shared_ptr<const PrescribedMotion> body,
                      std::shared_ptr<const PrescribedMotion> frame);
  /// Position less the frame's displacement since t = 0; body-axis linear
  /// velocity and acceleration less the frame's (resolved in body axes).
  BodyState state_at(Real time) const override;

 private:
  std::shared_ptr<const PrescribedMotion> m_body, m_frame;
};

}  // namespace oversea
