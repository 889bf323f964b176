/**
 * Inverse kinematics: the manual's {@link io.github.iksolver.ik.Bone} and
 * {@link io.github.iksolver.ik.JointSystem}, chains and trees read from URDF robot descriptions,
 * position, orientation and pose {@link io.github.iksolver.ik.Goal}s (with weights and priority
 * levels where several end effectors have goals at once), and the engine API
 * {@link io.github.iksolver.ik.IkSolver} for callers who solve many targets.
 *
 * <h2>Conventions</h2>
 * The axes, vectors and quaternions follow {@link io.github.iksolver.math}: right-handed, column
 * vectors, {@code (w, x, y, z)}. In addition:
 * <ul>
 *   <li><b>A chain</b> is the serial case of a <b>tree</b>: a bone may have several children, all
 *       starting at its end. The root bone starts at its world position; a child starts at its
 *       parent's end, {@code (L_parent, 0, 0)} in the parent's frame. A bone's frame is its
 *       parent's frame turned by the joint angle about the bone's axis of rotation, given in the
 *       parent's frame (the world's, for the root); the bone extends along its own +X. The end
 *       effectors are the ends of the bones without children, listed depth first (one, the end
 *       of the last bone, for a chain). A bone's joint is revolute (limited, by default to
 *       the manual's 0..180°), unlimited ({@code Bone.setUnlimited()}: continuous, wrapping), or a
 *       <b>ball joint</b> ({@code new Bone(parent, length, BallJoint)}): it turns about any axis,
 *       within a swing cone about its parent's +X (circular or elliptical) and a twist range about
 *       its own +X, and has three values, its rotation vector (axis times angle, radians, in the
 *       parent's frame, angle at most π). Its joint index covers all three: the values arrays,
 *       {@code getNumJoints()} and the Jacobian's columns count a ball three times.</li>
 *   <li><b>A chain or tree from URDF</b> is more general: each joint's origin is any rigid
 *       transform from its parent link's frame, its motion a rotation (revolute, limited;
 *       continuous, wrapping to (−π, π]) or a translation (prismatic) about or along an axis in
 *       its own frame; fixed joints are folded away; each end effector is a tip link's frame, in
 *       the order the tips were named. Joints are numbered depth first from the base, so a parent
 *       always comes before its children; that is the order of every values array.</li>
 *   <li><b>Several goals</b> (one per end effector) are met together. Goals of one priority level
 *       that cannot all be met land at their weighted least-squares optimum (Σ weight·|error|²);
 *       a lower level moves only in the null space of the levels above, never at their cost.
 *       The one-goal methods mean the first end effector.</li>
 *   <li><b>Angles are degrees</b> in {@code Bone} and {@code JointSystem}, as in the manual, except
 *       where a method says radians ({@code getJointValues}, {@code setJointValues},
 *       {@code getJacobian}, whose columns are per radian, and a ball joint's
 *       rotation vector). {@code IkSolver} and {@code Goal} use SI
 *       units throughout: radians, and metres (the chain's length unit).</li>
 *   <li><b>Orientation errors</b> are rotation vectors in the world frame, from the end effector's
 *       orientation to the target's.</li>
 *   <li><b>Indices</b> are 0-based from the root; end effectors are numbered in the order of
 *       {@code JointSystem.getEndEffectors()} and {@code IkSolver.getEffectorNames()}.</li>
 *   <li><b>Limits</b> bind every solver step: after a step every angle lies within its limits.</li>
 *   <li><b>Bad input</b> throws {@link java.lang.IllegalArgumentException} (or
 *       {@link java.lang.IndexOutOfBoundsException}) naming the parameter and the value, and changes
 *       nothing. No step produces a NaN or an infinity. Nothing here prints, and nothing here
 *       depends on graphics: a viewer plugs in through {@link io.github.iksolver.ik.BoneShape} and
 *       {@link io.github.iksolver.ik.ChainView}.</li>
 *   <li><b>Threads</b>: a joint system, its bones and its chain are one object graph confined to one
 *       thread at a time; even its getters write caches. An {@code IkSolver} owns a copy of the
 *       chain: one per thread, and threads share nothing.</li>
 *   <li><b>Seeds</b>: every solve, of {@code JointSystem} and of {@code IkSolver}, reseeds its restart
 *       generator with the solver's seed ({@code IkSolver.DEFAULT_SEED} unless set), so its answer
 *       depends only on the tree, the start, the goals and the seed, unless a time budget cuts it
 *       short. {@code moveToTarget()} uses the same seed and a work bound: it never depends on the clock.</li>
 *   <li><b>Work per frame</b>: every {@code moveToTarget()} does a bounded amount of work, whatever
 *       the chain and the target; a plan is sought a slice of solver steps a call, counted in
 *       steps, never timed.</li>
 *   <li><b>Goals out of reach</b> (farther from the first joint of the effector's path than the
 *       path reaches) spoil no other goal: goals on joints they do not share are met as if alone;
 *       goals sharing joints with them end at the weighted least-squares optimum.</li>
 * </ul>
 * The API's face over the engine: it may use {@code math} and every {@code engine} package (which
 * never use it back), and never the viewer, AWT or Swing; it never prints.
 */
package io.github.iksolver.ik;
