package io.github.iksolver.engine.urdf;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

/**
 * The tips a whole robot is solved for when none are named: the ends of its limbs. Of the leaf
 * links with a movable joint above them, in the file's order:
 * <ol>
 *   <li>a sensor, a marker or a bare frame, and a wheel, is left out: a link whose name holds one
 *       of the words of {@link #SENSOR_WORDS} (a camera, an IMU, a laser, a display, a LED, a
 *       logo, {@code ..._visual}, {@code ..._frame}) or {@link #WHEEL_WORDS}, unless it also names
 *       a tool ({@code tool_frame});</li>
 *   <li>a side branch is left out: a leaf fixed to a link that the limb goes on past (another
 *       branch of that link, or of a link between them, holds a movable joint), such as a
 *       quadruped's collision-only shoulder link beside its thigh joint, unless it names a tool
 *       (a hand's tool frame beside its fingers);</li>
 *   <li>a gripper's finger is left out for its hand: a leaf whose nearest movable joint mimics
 *       another joint, is mimicked, or is prismatic beside another prismatic joint on the same
 *       link stands for the link that joint hangs from (the hand), so that a gripper's tip is its
 *       hand (or the tool frame on it), not a finger;</li>
 *   <li>of the tips behind one movable joint (a flange, a hand and its tool frame, all fixed to the
 *       last joint), one is kept: the first whose name says tool ({@link #TOOL_WORDS}) and names no
 *       sensor, else the first that says tool, else the first.</li>
 * </ol>
 * A finger of a hand whose fingers turn (revolute joints) is the end of a limb, and stays. If the
 * rules leave nothing (a rotorcraft's propellers), the leaves are the tips.
 */
final class DefaultTips {
    /** Words (between underscores, hyphens, digits and case changes) that name a sensor or a visual-only frame. */
    static final Set<String> SENSOR_WORDS = Set.of("camera", "cam", "imu", "laser", "lidar", "sonar", "sensor",
            "kinect", "realsense", "velodyne", "optical", "depth", "rgb", "infrared", "display", "screen", "gps",
            "microphone", "speaker", "visual", "accelerometer", "gyro", "led", "logo", "skin", "world", "frame");
    /**
     * Words that name what carries or drives a robot (wheels, a motor's rotor, a propeller) rather than ends a limb.
     */
    static final Set<String> WHEEL_WORDS = Set.of("wheel", "caster", "castor", "track", "rotor", "propeller");
    /** Words that name nothing but a tool: a name with one of them is a tool's, whatever else it says. */
    private static final Set<String> PURE_TOOL_WORDS = Set.of("tool", "tcp", "flange");
    /** Words that name a tool frame. */
    static final Set<String> TOOL_WORDS = Set.of("tcp", "tool", "tool0", "flange", "ee", "eef", "effector",
            "grasp", "grasping", "gripper", "end");

    private DefaultTips() {
    }

    /**
     * @param model the robot
     * @param base the link the tips are solved from
     * @param leaves its leaf links below the base, in the file's order
     * @return the tips, in the file's order of the links kept
     */
    static List<String> choose(UrdfReader.Model model, String base, List<String> leaves) {
        // The joints of a gripper driven as one: those that mimic another, and those mimicked.
        Set<String> mimics = new HashSet<>();
        for (UrdfReader.JointElement joint : model.joints()) {
            if (!joint.mimic().isEmpty()) {
                mimics.add(joint.name());
                mimics.add(joint.mimic());
            }
        }
        Map<String, Boolean> moving = new HashMap<>();
        List<String> candidates = new ArrayList<>();
        for (String leaf : leaves) {
            if (!hasWord(leaf, TOOL_WORDS) && (hasWord(leaf, SENSOR_WORDS) || hasWord(leaf, WHEEL_WORDS))) {
                continue;
            }
            if (!hasWord(leaf, TOOL_WORDS) && isSideBranch(model, base, leaf, moving)) {
                continue;
            }
            String tip = leaf;
            UrdfReader.JointElement joint = movableAbove(model, base, leaf);
            // A finger, of one link or several: the hand it hangs from is the tip, if a joint moves the hand.
            while (joint != null && isFinger(model, joint, mimics) && movableAbove(model, base,
                    joint.parent()) != null) {
                tip = joint.parent();
                joint = movableAbove(model, base, tip);
            }
            if (joint != null && !candidates.contains(tip)) {
                candidates.add(tip);
            }
        }
        if (candidates.isEmpty()) {
            // Nothing but what the rules leave out (a rotorcraft's propellers): better the leaves than nothing.
            candidates.addAll(leaves);
        }
        // One tip a movable joint: the one that names a tool best, the first of equals.
        Map<UrdfReader.JointElement, String> chosen = new IdentityHashMap<>();
        for (String tip : candidates) {
            UrdfReader.JointElement joint = movableAbove(model, base, tip);
            String earlier = chosen.get(joint);
            if (earlier == null || toolness(tip) > toolness(earlier)) {
                chosen.put(joint, tip);
            }
        }
        List<String> tips = new ArrayList<>();
        for (String tip : candidates) {
            if (tip.equals(chosen.get(movableAbove(model, base, tip)))) {
                tips.add(tip);
            }
        }
        return tips;
    }

    /**
     * 2 for a tool's name ({@code tool_frame}), 1 for one that names a sensor too ({@code gripper_led_frame}), else 0.
     */
    private static int toolness(String link) {
        if (!hasWord(link, TOOL_WORDS)) {
            return 0;
        }
        return hasWord(link, SENSOR_WORDS) && !hasWord(link, PURE_TOOL_WORDS) ? 1 : 2;
    }

    /**
     * Whether {@code joint} drives a gripper's finger: it mimics another joint or is mimicked, or
     * it is prismatic beside another prismatic joint on the same link (two fingers on a hand). A
     * prismatic joint alone (a lift, a slide, a gantry's axis) moves a limb, not a finger.
     */
    private static boolean isFinger(UrdfReader.Model model, UrdfReader.JointElement joint, Set<String> mimics) {
        if (mimics.contains(joint.name())) {
            return true;
        }
        if (!joint.type().equals("prismatic")) {
            return false;
        }
        int prismatic = 0;
        for (UrdfReader.JointElement sibling : model.childJointsOf().get(joint.parent())) {
            prismatic += sibling.type().equals("prismatic") ? 1 : 0;
        }
        return prismatic >= 2;
    }

    /**
     * Whether {@code leaf} hangs by fixed joints off the side of a limb: some link between it and its nearest movable
     * joint carries another branch with a movable joint in it (a quadruped's collision-only shoulder link beside its
     * thigh, a frame on a forearm beside the wrist), so that the limb goes on past it and it ends nothing.
     */
    private static boolean isSideBranch(UrdfReader.Model model, String base, String leaf, Map<String, Boolean> moving) {
        String from = leaf;
        while (!from.equals(base)) {
            UrdfReader.JointElement joint = model.parentJointOf().get(from);
            if (joint == null || !joint.type().equals("fixed")) {
                return false;
            }
            for (UrdfReader.JointElement sibling : model.childJointsOf().getOrDefault(joint.parent(), List.of())) {
                if (sibling != joint && movesBelow(model, sibling, moving)) {
                    return true;
                }
            }
            from = joint.parent();
        }
        return false;
    }

    /**
     * Whether {@code joint} or a joint below it moves a limb on (a wheel's joint does not: a wheeled leg ends at its
     * contact frame); known answers kept by the child link.
     */
    private static boolean movesBelow(UrdfReader.Model model, UrdfReader.JointElement joint,
            Map<String, Boolean> moving) {
        if (!joint.type().equals("fixed") && !hasWord(joint.child(), WHEEL_WORDS)) {
            return true;
        }
        Boolean known = moving.get(joint.child());
        if (known != null) {
            return known;
        }
        boolean moves = false;
        for (UrdfReader.JointElement child : model.childJointsOf().getOrDefault(joint.child(), List.of())) {
            moves |= movesBelow(model, child, moving);
        }
        moving.put(joint.child(), moves);
        return moves;
    }

    /** The nearest joint between {@code base} and {@code link} that moves it (not fixed), or null if none does. */
    private static UrdfReader.JointElement movableAbove(UrdfReader.Model model, String base, String link) {
        for (String at = link; !at.equals(base); ) {
            UrdfReader.JointElement joint = model.parentJointOf().get(at);
            if (joint == null) {
                return null;
            }
            if (!joint.type().equals("fixed")) {
                return joint;
            }
            at = joint.parent();
        }
        return null;
    }

    /**
     * Whether the name holds one of {@code words} as a word of its own: words run between
     * underscores, hyphens and other marks, and break where a lower-case letter meets an upper-case
     * one or a letter meets a digit ({@code tool0} is {@code tool}, {@code headCamera} holds
     * {@code camera}). No regular expression: a robot's first load in a JVM would pay for one.
     */
    static boolean hasWord(String name, Set<String> words) {
        StringBuilder word = new StringBuilder();
        for (int i = 0; i <= name.length(); i++) {
            char c = i < name.length() ? name.charAt(i) : '_';
            boolean letter = Character.isLetter(c);
            // A word ends where a lower-case letter meets an upper-case one (headCamera), where the last
            // capital of a run begins a word (IMULink: IMU, Link), and at a digit or any other mark.
            boolean capitalStartsWord = i > 0 && i + 1 < name.length() && Character.isUpperCase(c)
                    && Character.isUpperCase(name.charAt(i - 1)) && Character.isLowerCase(name.charAt(i + 1));
            boolean breaks = !letter || capitalStartsWord || i > 0 && (Character.isUpperCase(c)
                    && Character.isLowerCase(name.charAt(i - 1)) || Character.isDigit(name.charAt(i - 1)));
            if (breaks && word.length() > 0) {
                if (words.contains(word.toString().toLowerCase(Locale.ROOT))) {
                    return true;
                }
                word.setLength(0);
            }
            if (letter) {
                word.append(c);
            }
        }
        return false;
    }
}
