package io.github.iksolver.ik;

/**
 * How a robot stands: on a base fixed in the world (an arm bolted down), or on a floating base
 * that the solvers move with the joints (a humanoid or a legged robot whose feet hold the ground
 * while the body follows). For a URDF robot see {@link JointSystem#fromUrdf(java.nio.file.Path,
 * RobotBase)}; for bones, {@link Bone#Bone(io.github.iksolver.math.Point3Df, double, double,
 * io.github.iksolver.math.Vector3f, RobotBase)}.
 *
 * <p>A floating base puts six values before the robot's own joints, in this order: the base's
 * position in the world ({@code x}, {@code y}, {@code z}, in the robot's length unit, metres for
 * URDF: the base link's origin, or the root bone's joint; joints {@code floating_base_x}, {@code
 * _y}, {@code _z}), then its orientation as a rotation vector in the world's axes ({@code rx},
 * {@code ry}, {@code rz}: axis times angle, in radians; the joint {@code floating_base}, one ball
 * joint, turning the robot about the base's origin). The rotation vector is kept within a half
 * turn and its Jacobian is exact for the solvers' steps, so the base turns as well at any
 * orientation as at rest. No limits and no velocity limits unless set by hand
 * ({@link JointSystem#setJointLimits}, {@link JointSystem#setJointVelocityLimit}); restarts and
 * solution searches redraw the joints and put the base back where the solve began; the reach ({@link
 * JointSystem#getMaxReach()}) and the tolerances drawn from it are the robot's own, without the
 * base's travel.
 */
public enum RobotBase {
    /** The base link's frame is the world's: the default. */
    FIXED,
    /** Six more values, the base link's position and rotation vector in the world, solved with the joints. */
    FLOATING
}
