// Writes bit-exact test vectors for asin and acos of src/antsoccer/sim/fdlibm.py.
//
// Usage (from the repository root):
//     java tools/fdlibm_vectors/AsinVectors.java [tests/data/fdlibm_asin_vectors.txt.gz]
//
// Every line is "<func> <arg bits> <result bits>", IEEE-754 bit patterns in hex, as in
// FdlibmVectors.java (kept apart so that the older file stays as it was).  The reference
// is java.lang.StrictMath (fdlibm); the program also checks that Math.asin / Math.acos,
// which TeamBots' teams call, give the same bits on this JVM.  The inputs come from a
// fixed-seed java.util.Random, so the file is reproducible.

import java.io.BufferedWriter;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashSet;
import java.util.Random;
import java.util.zip.GZIPOutputStream;

public class AsinVectors {
    static final long SEED = 0xa51_2ac05L;
    static final Random RNG = new Random(SEED);

    static String hex(double d) {
        return String.format("%016x", Double.doubleToRawLongBits(d));
    }

    static double fromWords(int hi, int lo) {
        return Double.longBitsToDouble(((long) hi << 32) | (lo & 0xffffffffL));
    }

    static double uniform(double a, double b) {
        return a + (b - a) * RNG.nextDouble();
    }

    static void add(LinkedHashSet<Long> s, double x) {
        s.add(Double.doubleToRawLongBits(x));
    }

    static void addBoth(LinkedHashSet<Long> s, double x, int ulps) {
        double up = x, down = x;
        add(s, x);
        add(s, -x);
        for (int i = 0; i < ulps; i++) {
            up = Math.nextUp(up);
            down = Math.nextDown(down);
            add(s, up);
            add(s, -up);
            add(s, down);
            add(s, -down);
        }
    }

    static LinkedHashSet<Long> inputs() {
        LinkedHashSet<Long> s = new LinkedHashSet<>();
        double[] specials = {
            0.0, 1.0, 0.5, 0.975, 0x1p-27, 0x1p-57, 0x1p-28, 0x1p-26, 0.1, 0.25, 0.75,
            0.9, 0.99, Math.sqrt(0.5), Math.sqrt(3) / 2, Double.MIN_VALUE, Double.MIN_NORMAL,
            Double.MAX_VALUE, Double.POSITIVE_INFINITY, 1.5, 2.0, 1e300,
        };
        for (double d : specials) {
            addBoth(s, d, 4);
        }
        s.add(Double.doubleToRawLongBits(Double.NaN));
        s.add(0xfff8000000000000L);
        s.add(0x7ff0000000000001L);
        // the high-word thresholds of the algorithm, with several low words
        int[] hws = {0x3e400000, 0x3c600000, 0x3fe00000, 0x3fef3333, 0x3fef3334, 0x3ff00000,
            0x3fdfffff, 0x3fefffff, 0x3e3fffff, 0x3c5fffff, 0x3c600001};
        int[] los = {0, 1, 0x7fffffff, 0x80000000, 0xffffffff};
        for (int hw : hws) {
            for (int lo : los) {
                addBoth(s, fromWords(hw, lo), 1);
            }
            for (int i = 0; i < 8; i++) {
                addBoth(s, fromWords(hw, RNG.nextInt()), 0);
            }
        }
        // every power of two up to 1
        for (int e = -1074; e <= 0; e++) {
            addBoth(s, Math.scalb(1.0, e), 0);
        }
        // uniform over [-1, 1] and over each branch
        for (int i = 0; i < 8000; i++) {
            add(s, uniform(-1, 1));
        }
        for (int i = 0; i < 2000; i++) {
            add(s, uniform(-0.5, 0.5));
            add(s, uniform(0.5, 0.975) * (RNG.nextBoolean() ? 1 : -1));
            add(s, uniform(0.975, 1.0) * (RNG.nextBoolean() ? 1 : -1));
        }
        for (int i = 0; i < 500; i++) {
            add(s, uniform(-1e-3, 1e-3));
            add(s, Math.nextDown(1.0) - uniform(0, 1e-9));
        }
        // the ratios MattiHetero takes asin of: min(1, R/d) and min(1, 1.9R/d), d a distance
        for (int i = 0; i < 2000; i++) {
            double dx = uniform(-3, 3), dy = uniform(-1.6, 1.6);
            double d = Math.sqrt(dx * dx + dy * dy);
            add(s, Math.min(1.0, 0.06 / d));
            add(s, Math.min(1.0, 0.11399999999999999 / d));
        }
        // random exponents and arbitrary bit patterns (|x| > 1, NaNs with payloads)
        for (int i = 0; i < 1000; i++) {
            long mant = RNG.nextLong() & ((1L << 52) - 1);
            long e = 1023 - 1 - RNG.nextInt(1022);
            long sign = RNG.nextBoolean() ? 0x8000000000000000L : 0L;
            s.add(sign | (e << 52) | mant);
        }
        for (int i = 0; i < 300; i++) {
            s.add(RNG.nextLong());
            s.add(RNG.nextLong() & 0x800fffffffffffffL);  // subnormals
        }
        return s;
    }

    public static void main(String[] args) throws IOException {
        String path = args.length > 0 ? args[0] : "tests/data/fdlibm_asin_vectors.txt.gz";
        LinkedHashSet<Long> xs = inputs();
        try (Writer w = new BufferedWriter(new OutputStreamWriter(
                new GZIPOutputStream(new FileOutputStream(path)), StandardCharsets.US_ASCII))) {
            w.write("# asin/acos vectors from java.lang.StrictMath, written by "
                + "tools/fdlibm_vectors/AsinVectors.java (java " + System.getProperty(
                    "java.version") + ", seed " + Long.toHexString(SEED) + ")\n");
            w.write("# <func> <arg bits> <result bits>, IEEE-754 doubles in hex\n");
            for (long b : xs) {
                double x = Double.longBitsToDouble(b);
                double r = StrictMath.asin(x);
                if (Double.doubleToLongBits(Math.asin(x)) != Double.doubleToLongBits(r)) {
                    throw new IllegalStateException("Math.asin != StrictMath.asin at " + hex(x));
                }
                w.write("asin " + hex(x) + " " + hex(r) + "\n");
            }
            for (long b : xs) {
                double x = Double.longBitsToDouble(b);
                double r = StrictMath.acos(x);
                if (Double.doubleToLongBits(Math.acos(x)) != Double.doubleToLongBits(r)) {
                    throw new IllegalStateException("Math.acos != StrictMath.acos at " + hex(x));
                }
                w.write("acos " + hex(x) + " " + hex(r) + "\n");
            }
        }
        System.out.println("wrote " + path + ": " + xs.size() + " inputs x 2 (asin, acos)");
    }
}
