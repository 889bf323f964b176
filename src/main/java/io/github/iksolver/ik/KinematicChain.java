package io.github.iksolver.ik;

import java.util.Arrays;

/**
 * The engine behind {@link Bone} and {@link JointSystem}: a serial chain of revolute joints held in
 * flat {@code double} arrays, in radians, with cached forward kinematics.
 *
 * <p>Joint {@code j} sits at the start of bone {@code j}. Bone {@code j}'s frame is its parent's
 * frame (the world, for the root), moved to the parent's end and rotated by {@code angle[j]} about
 * {@code axis[j]}, which is given in the parent's frame. The bone extends along its own +X by
 * {@code length[j]}. So {@code R_j = R_(j-1) · Rot(axis_j, angle_j)} and
 * {@code p_(j+1) = p_j + length_j · R_j x̂}.
 *
 * <p>Forward kinematics is recomputed only from the first joint that changed, in O(N), and
 * nothing here allocates once the arrays have grown to the chain's size. Not thread-safe.
 */
final class KinematicChain {
    private int size;
    private double baseX;
    private double baseY;
    private double baseZ;
    private double[] length = new double[4];
    /** Unit axes, three per joint, in the parent's frame. */
    private double[] axis = new double[12];
    private double[] angle = new double[4];
    private double[] minimum = new double[4];
    private double[] maximum = new double[4];
    private double reach;

    /** World orientation of each bone, nine per joint, row-major. */
    private double[] rotation = new double[36];
    /** World axis of each joint, three per joint. */
    private double[] worldAxis = new double[12];
    /** Start of each bone, three per joint, then the end effector. */
    private double[] position = new double[15];
    /** Frames of joints below this index are current. */
    private int validJoints;
    /** Counts changes, so that views of the chain can tell when they are stale. */
    private long revision;
    private final SineCosine trigonometry = new SineCosine();

    int size() {
        return size;
    }

    long revision() {
        return revision;
    }

    /** The sum of the bone lengths: no point farther than this from the base can be reached. */
    double reach() {
        return reach;
    }

    /** Appends a joint; the axis must be a unit vector and the angles radians. */
    int add(double boneLength, double axisX, double axisY, double axisZ, double angleRadians,
            double minimumRadians, double maximumRadians) {
        if (size == length.length) {
            grow(size * 2);
        }
        int j = size++;
        length[j] = boneLength;
        axis[3 * j] = axisX;
        axis[3 * j + 1] = axisY;
        axis[3 * j + 2] = axisZ;
        angle[j] = angleRadians;
        minimum[j] = minimumRadians;
        maximum[j] = maximumRadians;
        reach += boneLength;
        changedFrom(j);
        return j;
    }

    private void grow(int capacity) {
        length = Arrays.copyOf(length, capacity);
        axis = Arrays.copyOf(axis, 3 * capacity);
        angle = Arrays.copyOf(angle, capacity);
        minimum = Arrays.copyOf(minimum, capacity);
        maximum = Arrays.copyOf(maximum, capacity);
        rotation = Arrays.copyOf(rotation, 9 * capacity);
        worldAxis = Arrays.copyOf(worldAxis, 3 * capacity);
        position = Arrays.copyOf(position, 3 * capacity + 3);
    }

    private void changedFrom(int joint) {
        validJoints = Math.min(validJoints, joint);
        revision++;
    }

    void setBase(double x, double y, double z) {
        baseX = x;
        baseY = y;
        baseZ = z;
        changedFrom(0);
    }

    double length(int joint) {
        return length[joint];
    }

    void setLength(int joint, double boneLength) {
        reach += boneLength - length[joint];
        length[joint] = boneLength;
        changedFrom(joint);
    }

    double axis(int joint, int component) {
        return axis[3 * joint + component];
    }

    void setAxis(int joint, double x, double y, double z) {
        axis[3 * joint] = x;
        axis[3 * joint + 1] = y;
        axis[3 * joint + 2] = z;
        changedFrom(joint);
    }

    double angle(int joint) {
        return angle[joint];
    }

    void setAngle(int joint, double radians) {
        angle[joint] = radians;
        changedFrom(joint);
    }

    double minimum(int joint) {
        return minimum[joint];
    }

    double maximum(int joint) {
        return maximum[joint];
    }

    void setLimits(int joint, double minimumRadians, double maximumRadians) {
        minimum[joint] = minimumRadians;
        maximum[joint] = maximumRadians;
        revision++;
    }

    void copyAnglesTo(double[] destination) {
        System.arraycopy(angle, 0, destination, 0, size);
    }

    void setAngles(double[] source) {
        System.arraycopy(source, 0, angle, 0, size);
        changedFrom(0);
    }

    /** Sets every angle to {@code base[j] + fraction * step[j]}. */
    void setAngles(double[] base, double[] step, double fraction) {
        for (int j = 0; j < size; j++) {
            angle[j] = base[j] + fraction * step[j];
        }
        changedFrom(0);
    }

    /** Moves every angle that lies outside its limits onto the nearer limit. */
    void clampIntoLimits() {
        for (int j = 0; j < size; j++) {
            double clamped = Math.max(minimum[j], Math.min(maximum[j], angle[j]));
            if (clamped != angle[j]) {
                setAngle(j, clamped);
            }
        }
    }

    /** Brings the cached frames up to date, from the first joint that changed. */
    void update() {
        if (validJoints == size) {
            return;
        }
        if (validJoints == 0) {
            position[0] = baseX;
            position[1] = baseY;
            position[2] = baseZ;
        }
        for (int j = validJoints; j < size; j++) {
            frame(j);
        }
        validJoints = size;
    }

    private void frame(int j) {
        double ax = axis[3 * j];
        double ay = axis[3 * j + 1];
        double az = axis[3 * j + 2];
        trigonometry.compute(angle[j]);
        double c = trigonometry.cosine();
        double s = trigonometry.sine();
        double t = 1 - c;
        // Rodrigues' rotation about the unit axis, row-major.
        double l00 = t * ax * ax + c;
        double l01 = t * ax * ay - s * az;
        double l02 = t * ax * az + s * ay;
        double l10 = t * ax * ay + s * az;
        double l11 = t * ay * ay + c;
        double l12 = t * ay * az - s * ax;
        double l20 = t * ax * az - s * ay;
        double l21 = t * ay * az + s * ax;
        double l22 = t * az * az + c;
        int r = 9 * j;
        if (j == 0) {
            rotation[0] = l00;
            rotation[1] = l01;
            rotation[2] = l02;
            rotation[3] = l10;
            rotation[4] = l11;
            rotation[5] = l12;
            rotation[6] = l20;
            rotation[7] = l21;
            rotation[8] = l22;
            worldAxis[0] = ax;
            worldAxis[1] = ay;
            worldAxis[2] = az;
        } else {
            int p = r - 9;
            for (int row = 0; row < 3; row++) {
                double p0 = rotation[p + 3 * row];
                double p1 = rotation[p + 3 * row + 1];
                double p2 = rotation[p + 3 * row + 2];
                rotation[r + 3 * row] = p0 * l00 + p1 * l10 + p2 * l20;
                rotation[r + 3 * row + 1] = p0 * l01 + p1 * l11 + p2 * l21;
                rotation[r + 3 * row + 2] = p0 * l02 + p1 * l12 + p2 * l22;
                // The axis is fixed by its own rotation, so its world direction is the parent's R times it.
                worldAxis[3 * j + row] = p0 * ax + p1 * ay + p2 * az;
            }
        }
        double bone = length[j];
        position[3 * j + 3] = position[3 * j] + bone * rotation[r];
        position[3 * j + 4] = position[3 * j + 1] + bone * rotation[r + 3];
        position[3 * j + 5] = position[3 * j + 2] + bone * rotation[r + 6];
    }

    /** After {@link #update()}: coordinate {@code component} of the start of bone {@code joint}; {@code joint == size} is the end effector. */
    double position(int joint, int component) {
        return position[3 * joint + component];
    }

    /** After {@link #update()}: element {@code (row, column)} of bone {@code joint}'s world orientation. */
    double rotation(int joint, int row, int column) {
        return rotation[9 * joint + 3 * row + column];
    }

    double effector(int component) {
        return position[3 * size + component];
    }

    /**
     * After {@link #update()}: writes the Jacobian of the end-effector position with respect to
     * every joint angle (per radian) into {@code columns}, three per joint:
     * {@code worldAxis_j × (effector − p_j)}.
     */
    void jacobianColumns(double[] columns) {
        double ex = position[3 * size];
        double ey = position[3 * size + 1];
        double ez = position[3 * size + 2];
        for (int j = 0; j < size; j++) {
            double wx = worldAxis[3 * j];
            double wy = worldAxis[3 * j + 1];
            double wz = worldAxis[3 * j + 2];
            double dx = ex - position[3 * j];
            double dy = ey - position[3 * j + 1];
            double dz = ez - position[3 * j + 2];
            columns[3 * j] = wy * dz - wz * dy;
            columns[3 * j + 1] = wz * dx - wx * dz;
            columns[3 * j + 2] = wx * dy - wy * dx;
        }
    }
}
