// Writes bit-exact test vectors for the fdlibm port in src/antsoccer/sim/fdlibm.py.
//
// Usage (from the repository root):
//     java tools/fdlibm_vectors/FdlibmVectors.java [tests/data/fdlibm_vectors.txt.gz]
//
// Every line is "<func> <arg bits> [<arg2 bits>] <result bits>", IEEE-754 bit patterns
// in hex, e.g. "sin 3fe0000000000000 3fdeaee8744b05f0" or "atan2 <y> <x> <result>".
// The reference is java.lang.StrictMath (fdlibm), the library TeamBots ran on.
// The inputs come from a fixed-seed java.util.Random, so the file is reproducible.

import java.io.BufferedWriter;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.math.BigDecimal;
import java.math.MathContext;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Random;
import java.util.zip.GZIPOutputStream;

public class FdlibmVectors {
    static final long SEED = 0x5eed_f0d1_1b3dL;
    static final Random RNG = new Random(SEED);
    // 60 significant digits of pi: enough to find the double nearest to k*pi/4 for k < 1e4.
    static final BigDecimal PI_HP =
        new BigDecimal("3.14159265358979323846264338327950288419716939937510582097494");
    static final MathContext MC = new MathContext(80);

    static String hex(double d) {
        return String.format("%016x", Double.doubleToRawLongBits(d));
    }

    static double bits(long b) {
        return Double.longBitsToDouble(b);
    }

    static double fromWords(int hi, int lo) {
        return bits(((long) hi << 32) | (lo & 0xffffffffL));
    }

    static double uniform(double a, double b) {
        return a + (b - a) * RNG.nextDouble();
    }

    /** A random double with the given unbiased binary exponent (normal range), random sign. */
    static double withExponent(int e) {
        long mant = RNG.nextLong() & ((1L << 52) - 1);
        long sign = RNG.nextBoolean() ? 0x8000000000000000L : 0L;
        return bits(sign | ((long) (e + 1023) << 52) | mant);
    }

    static void addWithNeighbours(LinkedHashSet<Long> set, double x, int ulps) {
        set.add(Double.doubleToRawLongBits(x));
        double up = x, down = x;
        for (int i = 0; i < ulps; i++) {
            up = Math.nextUp(up);
            down = Math.nextDown(down);
            set.add(Double.doubleToRawLongBits(up));
            set.add(Double.doubleToRawLongBits(down));
        }
    }

    static void addBoth(LinkedHashSet<Long> set, double x, int ulps) {
        addWithNeighbours(set, x, ulps);
        addWithNeighbours(set, -x, ulps);
    }

    static List<Double> unaryInputs() {
        LinkedHashSet<Long> s = new LinkedHashSet<>();
        // special values
        double[] specials = {
            0.0, Double.POSITIVE_INFINITY, Double.MIN_VALUE, Double.MIN_NORMAL,
            Double.MAX_VALUE, Math.PI, Math.PI / 2, Math.PI / 4, 3 * Math.PI / 4,
            3 * Math.PI / 2, 2 * Math.PI, 1.0, 0.5, 2.0, 0.3, 0.78125, 0.4375, 0.6875,
            1.1875, 2.4375, 0x1p-27, 0x1p-29, 0x1p66, 0x1p19 * Math.PI / 2,
            0x1p20 * Math.PI / 2, 1e300, 1e-300, 1e308,
        };
        for (double d : specials) {
            addBoth(s, d, 4);
        }
        s.add(Double.doubleToRawLongBits(Double.NaN));
        s.add(0xfff8000000000000L);  // negative quiet NaN
        s.add(0x7ff0000000000001L);  // signalling NaN pattern
        s.add(0x7fffffffffffffffL);
        s.add(0x000fffffffffffffL);  // largest subnormal
        s.add(0x800fffffffffffffL);
        // high-word thresholds used by the algorithms, with several low words
        int[] hws = {
            0x3e400000, 0x3e200000, 0x3fd33333, 0x3fe90000, 0x3fe921fb, 0x3fe921fc,
            0x3ff921fb, 0x4002d97c, 0x4002d97b, 0x413921fb, 0x413921fc, 0x3fdc0000,
            0x3fe60000, 0x3ff30000, 0x40038000, 0x44100000, 0x440fffff, 0x7fefffff,
            0x7ff00000, 0x400921fb, 0x4012d97c, 0x401921fb, 0x404921fb, 0x4049ffff,
        };
        int[] los = {0, 1, 0x54442d18, 0x54442d17, 0x54442d19, 0x7fffffff, 0x80000000, 0xffffffff};
        for (int hw : hws) {
            for (int lo : los) {
                addBoth(s, fromWords(hw, lo), 1);
            }
            for (int i = 0; i < 4; i++) {
                addBoth(s, fromWords(hw, RNG.nextInt()), 0);
            }
        }
        // all powers of two (both signs for every seventh exponent)
        for (int e = -1074; e <= 1023; e++) {
            double p = Math.scalb(1.0, e);
            s.add(Double.doubleToRawLongBits(p));
            if (e % 7 == 0) {
                s.add(Double.doubleToRawLongBits(-p));
            }
        }
        // small integers and halves
        for (int i = 1; i <= 64; i++) {
            addBoth(s, i, 0);
            addBoth(s, i + 0.5, 0);
        }
        // multiples and near multiples of pi/4 up to ~1e3
        double pio4 = Math.PI / 4;
        for (int k = 1; k <= 1300; k++) {
            addWithNeighbours(s, k * pio4, 1);
            addWithNeighbours(s, -k * pio4, 0);
            double nearest = PI_HP.multiply(BigDecimal.valueOf(k), MC)
                .divide(BigDecimal.valueOf(4), MC).doubleValue();
            addWithNeighbours(s, nearest, 1);
        }
        // hardest case for the argument reduction (closest double to a multiple of pi/2)
        addBoth(s, 6381956970095103.0 * Math.scalb(1.0, 797), 3);
        // the simulator's range: angles and small coordinates
        for (int i = 0; i < 6000; i++) {
            s.add(Double.doubleToRawLongBits(uniform(-10, 10)));
        }
        for (int i = 0; i < 1000; i++) {
            s.add(Double.doubleToRawLongBits(uniform(-1000, 1000)));
        }
        for (int i = 0; i < 400; i++) {
            s.add(Double.doubleToRawLongBits(uniform(-1e-3, 1e-3)));
        }
        // around the medium/large reduction boundary 2^19*pi/2 .. 2^20*pi/2
        for (int i = 0; i < 500; i++) {
            double t = uniform(0.9 * 0x1p19 * Math.PI / 2, 1.1 * 0x1p20 * Math.PI / 2);
            s.add(Double.doubleToRawLongBits(RNG.nextBoolean() ? t : -t));
        }
        // random exponents, all magnitudes
        for (int i = 0; i < 1500; i++) {
            s.add(Double.doubleToRawLongBits(withExponent(-1022 + RNG.nextInt(2046))));
        }
        // huge: beyond 2^20*pi/2 (large-argument reduction), and beyond 1e300
        for (int i = 0; i < 1500; i++) {
            s.add(Double.doubleToRawLongBits(withExponent(21 + RNG.nextInt(1003))));
        }
        for (int i = 0; i < 300; i++) {
            s.add(Double.doubleToRawLongBits(withExponent(997 + RNG.nextInt(27))));
        }
        // arbitrary bit patterns (includes subnormals, NaNs with payloads)
        for (int i = 0; i < 1000; i++) {
            s.add(RNG.nextLong());
        }
        for (int i = 0; i < 200; i++) {
            s.add(RNG.nextLong() & 0x800fffffffffffffL);  // subnormals
        }
        List<Double> out = new ArrayList<>();
        for (long b : s) {
            out.add(bits(b));
        }
        return out;
    }

    static void addPair(List<double[]> pairs, LinkedHashSet<String> seen, double y, double x) {
        String key = hex(y) + hex(x);
        if (seen.add(key)) {
            pairs.add(new double[] {y, x});
        }
    }

    static List<double[]> atan2Inputs() {
        List<double[]> p = new ArrayList<>();
        LinkedHashSet<String> seen = new LinkedHashSet<>();
        double[] sp = {
            0.0, -0.0, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN,
            Double.MIN_VALUE, -Double.MIN_VALUE, Double.MIN_NORMAL, -Double.MIN_NORMAL,
            1.0, -1.0, Math.nextUp(1.0), Math.nextDown(1.0), Double.MAX_VALUE,
            -Double.MAX_VALUE, Math.PI, -Math.PI, 0.5, -2.5, 1e-300, -1e300, 3.0, -3.0,
            0x1p60, 0x1p-60, 0x1p61, -0x1p-61,
        };
        for (double y : sp) {
            for (double x : sp) {
                addPair(p, seen, y, x);
            }
        }
        // the simulator's range
        for (int i = 0; i < 8000; i++) {
            addPair(p, seen, uniform(-3, 3), uniform(-3, 3));
        }
        for (int i = 0; i < 2000; i++) {
            addPair(p, seen, uniform(-10, 10), uniform(-10, 10));
        }
        // equal and opposite magnitudes (results near multiples of pi/4)
        for (int i = 0; i < 300; i++) {
            double v = uniform(-10, 10);
            addPair(p, seen, v, v);
            addPair(p, seen, v, -v);
            addPair(p, seen, v, Math.nextUp(v));
        }
        // x == 1 goes straight to atan(y); neighbours of 1 do not
        for (int i = 0; i < 300; i++) {
            double y = uniform(-5, 5);
            addPair(p, seen, y, 1.0);
            addPair(p, seen, y, i % 2 == 0 ? Math.nextUp(1.0) : Math.nextDown(1.0));
        }
        // one argument zero, signed zero or infinite, the other random
        double[] edge = {0.0, -0.0, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = 0; i < 150; i++) {
            double v = RNG.nextBoolean() ? uniform(-10, 10)
                : withExponent(-1022 + RNG.nextInt(2046));
            double e = edge[i % 4];
            addPair(p, seen, v, e);
            addPair(p, seen, e, v);
        }
        // tiny and huge ratios: exponent differences around the +-60 cut-offs
        for (int d = -70; d <= 70; d++) {
            int n = (Math.abs(d) >= 55 && Math.abs(d) <= 65) ? 24 : 6;
            for (int i = 0; i < n; i++) {
                int ex = -400 + RNG.nextInt(800);
                addPair(p, seen, withExponent(ex + d), withExponent(ex));
            }
        }
        // huge and tiny magnitudes, subnormals, overflowing / underflowing quotients
        for (int i = 0; i < 1500; i++) {
            addPair(p, seen, withExponent(-1022 + RNG.nextInt(2046)),
                withExponent(-1022 + RNG.nextInt(2046)));
        }
        for (int i = 0; i < 300; i++) {
            addPair(p, seen, bits(RNG.nextLong() & 0x800fffffffffffffL),
                bits(RNG.nextLong() & 0x800fffffffffffffL));
            addPair(p, seen, bits(RNG.nextLong() & 0x800fffffffffffffL),
                withExponent(-1022 + RNG.nextInt(2046)));
        }
        for (int i = 0; i < 800; i++) {
            addPair(p, seen, bits(RNG.nextLong()), bits(RNG.nextLong()));
        }
        return p;
    }

    public static void main(String[] args) throws IOException {
        String path = args.length > 0 ? args[0] : "tests/data/fdlibm_vectors.txt.gz";
        List<Double> xs = unaryInputs();
        List<double[]> pairs = atan2Inputs();
        try (Writer w = new BufferedWriter(new OutputStreamWriter(
                new GZIPOutputStream(new FileOutputStream(path)), StandardCharsets.US_ASCII))) {
            w.write("# fdlibm vectors from java.lang.StrictMath, written by "
                + "tools/fdlibm_vectors/FdlibmVectors.java (java " + System.getProperty(
                    "java.version") + ", seed " + Long.toHexString(SEED) + ")\n");
            w.write("# <func> <arg bits> [<x bits>] <result bits>, IEEE-754 doubles in hex\n");
            for (double x : xs) {
                w.write("sin " + hex(x) + " " + hex(StrictMath.sin(x)) + "\n");
            }
            for (double x : xs) {
                w.write("cos " + hex(x) + " " + hex(StrictMath.cos(x)) + "\n");
            }
            for (double x : xs) {
                w.write("atan " + hex(x) + " " + hex(StrictMath.atan(x)) + "\n");
            }
            for (double[] yx : pairs) {
                w.write("atan2 " + hex(yx[0]) + " " + hex(yx[1]) + " "
                    + hex(StrictMath.atan2(yx[0], yx[1])) + "\n");
            }
        }
        System.out.println("wrote " + path + ": " + xs.size() + " unary inputs x 3, "
            + pairs.size() + " atan2 pairs");
    }
}
