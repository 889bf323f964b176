package io.github.iksolver.demo;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolveResult;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;

import java.io.PrintStream;
import java.util.Locale;

/**
 * The command-line demo: the manual's three-bone arm chasing a target, step by step as the
 * manual's main loop does, then solved outright. {@code --target x,y,z} picks the target.
 */
public final class Main {
    private static final Point3Df DEFAULT_TARGET = new Point3Df(3, 0, -4);

    private Main() {
    }

    /**
     * Runs the demo.
     *
     * @param args nothing, or {@code --target x,y,z}
     */
    public static void main(String[] args) {
        Point3Df target;
        try {
            target = parseTarget(args);
        } catch (IllegalArgumentException e) {
            System.err.println("iksolver: " + e.getMessage());
            System.err.println("usage: java -jar iksolver.jar [--target x,y,z]");
            System.exit(2);
            return;
        }
        run(target, System.out);
    }

    static Point3Df parseTarget(String[] args) {
        if (args.length == 0) {
            return DEFAULT_TARGET;
        }
        if (args.length != 2 || !args[0].equals("--target")) {
            throw new IllegalArgumentException("unexpected arguments: " + String.join(" ", args));
        }
        String[] parts = args[1].split(",");
        if (parts.length != 3) {
            throw new IllegalArgumentException("--target takes x,y,z, was " + args[1]);
        }
        try {
            return Point3Df.of(Double.parseDouble(parts[0].trim()), Double.parseDouble(parts[1].trim()),
                    Double.parseDouble(parts[2].trim()));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--target takes three numbers, was " + args[1], e);
        }
    }

    /** The manual's arm: bones of 2, 3 and 2 about +Y, named as the original program named them. */
    static JointSystem manualArm() {
        Bone root = new Bone(new Point3Df(0, 0, 0), 2, 0, new Vector3f(0, 1, 0));
        Bone bicep = new Bone(root, 3, 0, new Vector3f(0, 1, 0));
        Bone forearm = new Bone(bicep, 2, 0, new Vector3f(0, 1, 0));
        root.setName("root");
        bicep.setName("bicep");
        forearm.setName("forearm");
        return new JointSystem(root);
    }

    static void run(Point3Df target, PrintStream out) {
        JointSystem arm = manualArm();
        arm.setDesiredEndEffectorPos(target);
        out.printf(Locale.ROOT, "The manual's arm (bones 2, 3, 2 about +Y, limits 0..180°), end effector at %s%n",
                format(arm.getEndEffectorPos()));
        out.printf(Locale.ROOT, "Target %s, %.3f from the root (reach %.1f)%n%n", format(target),
                target.distance(arm.getJointPos(0)), arm.getMaxReach());
        out.println("frame  root°     bicep°    forearm°  end effector                 error");
        int frame = 0;
        boolean resting = false;
        for (; frame < 200 && !resting; frame++) {
            if (frame % 5 == 0) {
                printFrame(out, frame, arm);
            }
            double before = arm.getError();
            arm.moveToTarget();
            resting = arm.getError() == before;
        }
        printFrame(out, frame, arm);
        out.println(arm.getError() <= arm.getTolerance()
                ? "reached the target: the arm is at rest"
                : "at rest: no step of moveToTarget() brings the end effector closer from here");
        arm.setJointValues(new double[arm.getNumJoints()]);
        SolveResult result = arm.solve();
        out.printf(Locale.ROOT, "%nsolve() from the rest pose: %s after %d steps, error %.2e%n",
                result.converged() ? "converged" : "closest pose found", result.iterations(), result.error());
        for (int i = 0; i < arm.getNumJoints(); i++) {
            out.printf(Locale.ROOT, "  %-8s %9.4f°%n", arm.get(i).getName(), arm.getJointAngle(i));
        }
        out.printf(Locale.ROOT, "  end effector %s%n", format(arm.getEndEffectorPos()));
    }

    private static void printFrame(PrintStream out, int frame, JointSystem arm) {
        out.printf(Locale.ROOT, "%5d  %8.3f  %8.3f  %8.3f  %-28s %.2e%n", frame, arm.getJointAngle(0),
                arm.getJointAngle(1), arm.getJointAngle(2), format(arm.getEndEffectorPos()), arm.getError());
    }

    private static String format(Point3Df p) {
        return String.format(Locale.ROOT, "(%.4f, %.4f, %.4f)", p.getX(), p.getY(), p.getZ());
    }
}
