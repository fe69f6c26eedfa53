#!/usr/bin/python3
"""The scripted pursuit (turn to the target, match its altitude, fly at it), with a video of one episode.

    PYTHONPATH=build/python /usr/bin/python3 examples/scripted_rollout.py --episodes 20 --frames runs/scripted
"""

import argparse
import os
import zlib
import struct

import trackgym


def write_png(path, image):
    """An RGB uint8 array as a PNG (no dependency beyond the standard library)."""
    h, w, _ = image.shape
    raw = b"".join(b"\x00" + image[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/basic.yaml", help="preset file")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--frames", help="write the first episode's rendered steps as PNGs into this directory")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a config key")
    args = parser.parse_args()

    env = trackgym.DroneEnv(args.config, overrides=dict(kv.split("=", 1) for kv in args.set),
                            render_mode="rgb_array")
    if args.frames:
        os.makedirs(args.frames, exist_ok=True)
    successes, steps = 0, 0
    for episode in range(args.episodes):
        env.reset(seed=args.seed + episode)
        record = args.frames and episode == 0
        t = 0
        while True:
            if record:
                write_png(os.path.join(args.frames, f"frame_{t:03d}.png"), env.render())
            _, _, terminated, truncated, info = env.step(env.scripted_action())
            t += 1
            if terminated or truncated:
                break
        if info["termination"] == "intercepted":
            successes += 1
            steps += info["step"]
    print(f"scripted pursuit, {args.episodes} episodes: success {100.0 * successes / args.episodes:.0f}%, "
          f"mean interception steps {steps / successes if successes else float('nan'):.0f}")


if __name__ == "__main__":
    main()
