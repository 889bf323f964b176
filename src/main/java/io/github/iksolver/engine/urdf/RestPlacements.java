package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.kinematics.BallRotation;

import java.util.ArrayList;
import java.util.List;

/**
 * Places the links a joint system does not span (a finger the system leaves out, the links
 * above its base) with every joint in between at its rest value: 0, clamped into its limits,
 * the value a system read from the file starts at.
 */
public final class RestPlacements {
    private RestPlacements() {
    }

    static void placeTheRest(UrdfReader.Model model, String base, LinkPlacements placements) {
        int most = model.linkOrder().size();
        double[][] baseFromRoot = fromRoot(model, base);
        String baseRoot = rootOf(model, base);
        for (String link : model.linkOrder()) {
            if (placements.contains(link)) {
                continue;
            }
            List<UrdfReader.JointElement> above = new ArrayList<>();
            String reached = link;
            while (!placements.contains(reached) && above.size() <= most) {
                UrdfReader.JointElement joint = model.parentJointOf().get(reached);
                if (joint == null) {
                    break;
                }
                above.add(joint);
                reached = joint.parent();
            }
            if (above.size() > most) {
                continue; // a cycle: such links belong to no tree
            }
            if (placements.contains(reached)) {
                double[] offset = placements.offset(reached);
                double[] rotation = java.util.Arrays.copyOf(offset, 9);
                double[] translation = java.util.Arrays.copyOfRange(offset, 9, 12);
                for (int i = above.size() - 1; i >= 0; i--) {
                    double[][] step = rest(above.get(i));
                    translation = UrdfReader.transform(rotation, translation, step[1]);
                    rotation = UrdfReader.multiply(rotation, step[0]);
                }
                placements.add(link, placements.joint(reached), rotation, translation);
            } else {
                double[][] fromRoot = fromRoot(model, link);
                if (fromRoot == null || baseFromRoot == null || !rootOf(model, link).equals(baseRoot)) {
                    continue; // another tree of the file: not part of this robot
                }
                // inverse(base) · link: R_bᵀ R_l, R_bᵀ (t_l − t_b)
                double[] inverse = transpose(baseFromRoot[0]);
                double[] difference = {fromRoot[1][0] - baseFromRoot[1][0], fromRoot[1][1] - baseFromRoot[1][1],
                    fromRoot[1][2] - baseFromRoot[1][2]};
                placements.add(link, -1, UrdfReader.multiply(inverse, fromRoot[0]),
                        UrdfReader.transform(inverse, new double[3], difference));
            }
        }
        placements.orderAs(model.linkOrder());
    }

    /** The link's rest transform from the root of its tree, {rotation, translation}; null on a cycle. */
    private static double[][] fromRoot(UrdfReader.Model model, String link) {
        List<UrdfReader.JointElement> above = new ArrayList<>();
        String reached = link;
        while (true) {
            UrdfReader.JointElement joint = model.parentJointOf().get(reached);
            if (joint == null) {
                break;
            }
            above.add(joint);
            reached = joint.parent();
            if (above.size() > model.linkOrder().size()) {
                return null;
            }
        }
        double[] rotation = UrdfReader.identity();
        double[] translation = new double[3];
        for (int i = above.size() - 1; i >= 0; i--) {
            double[][] step = rest(above.get(i));
            translation = UrdfReader.transform(rotation, translation, step[1]);
            rotation = UrdfReader.multiply(rotation, step[0]);
        }
        return new double[][] {rotation, translation};
    }

    private static String rootOf(UrdfReader.Model model, String link) {
        String reached = link;
        for (int i = 0; i <= model.linkOrder().size(); i++) {
            UrdfReader.JointElement joint = model.parentJointOf().get(reached);
            if (joint == null) {
                return reached;
            }
            reached = joint.parent();
        }
        return "";
    }

    /** A joint's transform at its rest value: its origin, then its motion. */
    static double[][] rest(UrdfReader.JointElement joint) {
        double value = joint.type().equals("fixed") ? 0 : Math.max(joint.lower(), Math.min(joint.upper(), 0));
        double[] axis = joint.axis();
        if (value == 0) {
            return new double[][] {joint.rotation(), joint.translation()};
        }
        if (joint.type().equals("prismatic")) {
            double[] along = {axis[0] * value, axis[1] * value, axis[2] * value};
            return new double[][] {joint.rotation(), UrdfReader.transform(joint.rotation(), joint.translation(),
                    along)};
        }
        double[] turn = new double[9];
        BallRotation.axisAngle(axis[0], axis[1], axis[2], value, turn);
        return new double[][] {UrdfReader.multiply(joint.rotation(), turn), joint.translation()};
    }

    private static double[] transpose(double[] r) {
        return new double[] {r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]};
    }
}
