"""The live viewer: a trial on the gap course in MuJoCo's viewer window, the C++ controller
stepping the very MjModel/MjData the window shows.

    python examples/live_viewer.py                      # needs a display
    xvfb-run -s "-screen 0 1280x720x24" python examples/live_viewer.py --screenshot shot.png

--screenshot grabs the X screen once the robot has walked --at seconds (PIL.ImageGrab) and closes
the window at the end of the trial.
"""
import argparse

import sarnwalk

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--course", default="gap")
parser.add_argument("--duration", type=float, default=10.0)
parser.add_argument("--speed", type=float, default=1.0, help="simulated s per wall s (0 = max)")
parser.add_argument("--screenshot", help="PNG of the screen at --at s")
parser.add_argument("--at", type=float, default=2.0)
args = parser.parse_args()

state = {"taken": False}


def on_tick(trial, viewer):
    if args.screenshot and not state["taken"] and trial.time >= args.at:
        from PIL import ImageGrab

        import time
        time.sleep(3.0)  # the viewer's render thread draws the synced frame (slow in software GL)
        ImageGrab.grab().save(args.screenshot)
        state["taken"] = True
        print(f"wrote {args.screenshot} at t = {trial.time:.2f} s")


summary = sarnwalk.view(args.course, duration=args.duration, speed=args.speed,
                        close_at_end=bool(args.screenshot), on_tick=on_tick)
print({k: summary[k] for k in ("success", "distance_m", "fell", "ticks")})
