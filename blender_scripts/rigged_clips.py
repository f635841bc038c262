"""The example clips of the rigged founders (wave, walk, smile) as key
frames: pose-space bone rotations and shape-key values, pure arithmetic on
mathutils types (no bpy), used by make_rigged_founders.py."""

import math

from mathutils import Quaternion, Vector


def log(*a):
    print("[make_rigged_founders]", *a, flush=True)


def smooth(x):
    """0 -> 0, 1 -> 1, flat at both ends."""
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def axis_angle(axis, degrees):
    return Quaternion(Vector(axis).normalized(), math.radians(degrees))


def swing(a, b):
    """The smallest rotation taking direction a to direction b."""
    return Vector(a).normalized().rotation_difference(Vector(b).normalized())


def to_basis(rest, parent, deltas):
    """Pose-space (Blender pose-bone basis) rotations of the bones named in
    `deltas`, given each bone's world rotation away from its rest pose (its
    total delta T, about its own head; a bone without one moves with its parent):
    basis = R^-1 (T_parent^-1 T) R, with R the bone's rest orientation."""
    def total(n):
        while n:
            if n in deltas:
                return deltas[n]
            n = parent[n]
        return Quaternion()
    out = {}
    for n, t in deltas.items():
        tp = total(parent[n])
        out[n] = rest[n].inverted() @ tp.inverted() @ t @ rest[n]
    return out


def wave_clip(ends, rest, parent):
    """Frames 0..48: raise the right arm (0-10: upper arm out to the side a
    little above the shoulder, forearm up, palm forward), wave the forearm
    twice (10-38), lower it (38-48). Returns [(frame, {bone: basis}), ...]."""
    d = {n: Vector((ends[n][1] - ends[n][0]).tolist()) for n in ("upperarm_r", "lowerarm_r")}
    thumb = Vector(ends["thumb_01_r"][0].tolist()) - Vector(ends["middle_01_r"][0].tolist())
    # The body's right is -X, its front -Y, up +Z (Blender axes).
    t_upper = swing(d["upperarm_r"], (-0.95, -0.15, 0.25))

    def raised(wave):
        """Bone deltas of the raised arm, the forearm tilted `wave` degrees outwards."""
        tilt = math.radians(wave)
        fore = swing(t_upper @ d["lowerarm_r"], (-math.sin(tilt), -0.15, math.cos(tilt))) @ t_upper
        # turn the forearm about its own axis so the palm faces forward: the thumb
        # then points towards the head (+X), seen along the forearm
        axis = (fore @ d["lowerarm_r"]).normalized()
        have = fore @ thumb
        want = Vector((1.0, 0.0, 0.0))
        have, want = (v - v.dot(axis) * axis for v in (have, want))
        twist = math.atan2(axis.dot(have.cross(want)), have.dot(want))
        fore_tw = Quaternion(axis, 0.6 * twist) @ fore     # pronation shared by forearm and wrist
        hand_tw = Quaternion(axis, twist) @ fore
        # the hand lags the forearm's wave a little, about the body's front axis
        hand_tw = Quaternion((0.0, 1.0, 0.0), math.radians(0.4 * wave)) @ hand_tw
        return fore_tw, hand_tw, twist

    frames = []
    for f in range(0, 49):
        up = smooth(f / 10.0) if f <= 10 else (1.0 - smooth((f - 38) / 10.0) if f >= 38 else 1.0)
        wave = 0.0
        if 10 <= f <= 38:
            wave = 22.0 * math.sin(2.0 * math.pi * 2.0 * (f - 10) / 28.0)
        fore, hand_q, twist = raised(wave)
        deltas = {"upperarm_r": Quaternion().slerp(t_upper, up),
                  "lowerarm_r": Quaternion().slerp(fore, up),
                  "hand_r": Quaternion().slerp(hand_q, up)}
        if f == 24:
            log(f"wave: palm twist {math.degrees(twist):.0f} deg at the middle frame")
        frames.append((f, to_basis(rest, parent, deltas)))
    return frames


def walk_clip(rest, parent):
    """Frames 0..24, a loop (frame 24 = frame 0): hips, knees, ankles, arms,
    pelvis and spine counter-twist; rotations only, no root motion."""
    def about_x(deg):  # about the body's left-right axis; +deg swings a limb forward (-Y)
        return axis_angle((1, 0, 0), -deg)

    def about_z(deg):
        return axis_angle((0, 0, 1), deg)
    frames = []
    for f in range(0, 25):
        ph = 2.0 * math.pi * f / 24.0
        deltas = {}
        pelvis = about_z(4.0 * math.sin(ph))
        deltas["pelvis"] = pelvis
        # the shoulders (spine_02 and above) turn against the pelvis
        deltas["spine_02"] = about_z(-3.0 * math.sin(ph))
        for side, sign in (("l", 1.0), ("r", -1.0)):
            s = sign * math.sin(ph)          # +1: this leg fully forward
            c = sign * math.cos(ph)          # > 0: this leg swinging forward
            hip = about_x(22.0 * s)
            knee = about_x(-(5.0 + 45.0 * max(0.0, c) ** 1.5))   # the lower leg folds back
            ankle = about_x(10.0 * max(0.0, c) - 8.0 * max(0.0, -s))
            deltas[f"thigh_{side}"] = pelvis @ hip
            deltas[f"calf_{side}"] = deltas[f"thigh_{side}"] @ knee
            deltas[f"foot_{side}"] = deltas[f"calf_{side}"] @ ankle
            shoulder_base = deltas["spine_02"]
            arm = about_x(-18.0 * s)         # the arm swings against its own side's leg
            elbow = about_x(15.0 + 10.0 * max(0.0, -s))
            deltas[f"upperarm_{side}"] = shoulder_base @ arm
            deltas[f"lowerarm_{side}"] = deltas[f"upperarm_{side}"] @ elbow
        frames.append((f, to_basis(rest, parent, deltas)))
    return frames


SMILE_KEYS = {"mouthSmileLeft": 1.0, "mouthSmileRight": 1.0, "eyeSquintLeft": 0.6, "eyeSquintRight": 0.6}


def smile_clip():
    """Frames 0..36: up to full smile (0-12), hold (12-24), back (24-36);
    the squints follow at 0.6."""
    frames = []
    for f in range(0, 37):
        v = smooth(f / 12.0) if f <= 12 else (1.0 if f <= 24 else 1.0 - smooth((f - 24) / 12.0))
        frames.append((f, {k: peak * v for k, peak in SMILE_KEYS.items()}))
    return frames


def continuous(frames):
    """Flip quaternion signs so consecutive keys of a bone are on one hemisphere."""
    last = {}
    for _f, keys in frames:
        for n, q in keys.items():
            if n in last and last[n].dot(q) < 0:
                q.negate()
            last[n] = q
    return frames
