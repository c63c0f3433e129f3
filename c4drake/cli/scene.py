"""`c4drake render BOARD.txt --view person|robot --out FILE.png` and `c4drake read FILE.png [--json]`."""
from __future__ import annotations

import argparse
import json
import sys

from c4drake.cli.args import image_path, picture_width
from c4drake.game.board import Board


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("render", help="draw a board (board text file) as a camera picture")
    p.add_argument("board_file", metavar="BOARD.txt", help="board text, top row first (or a JSON list)")
    p.add_argument("--view", choices=("person", "robot"), default="robot",
                   help="whose camera: the robot's (default; what `read` reads) or the person's")
    p.add_argument("--out", metavar="FILE.png", type=image_path, help="write the picture here (.png, .jpg, .bmp)")
    p.add_argument("--terminal", action="store_true", help="also print it as colour half-blocks")
    p.add_argument("--width", type=picture_width, default=56, help="half-block width in characters (8-400)")
    p.set_defaults(func=_render)
    r = sub.add_parser("read", help="read the board from a robot-camera picture")
    r.add_argument("image", metavar="FILE.png")
    r.add_argument("--view", choices=("person", "robot"), default="robot")
    r.add_argument("--json", action="store_true", help='print {"board": [...], "confident": true}')
    r.set_defaults(func=_read)


def _render(args: argparse.Namespace) -> int:
    if not args.out and not args.terminal:
        raise ValueError("say where the picture goes: --out FILE.png and/or --terminal")
    board = Board.load(args.board_file)
    from c4drake.perceive.render import Renderer, save_png
    from dialogue.pictures import to_halfblocks
    renderer = Renderer()
    image = renderer.render(board, args.view)
    if args.out:
        save_png(image, args.out)
    if args.terminal:
        x0, y0, x1, y1 = renderer.board_box(args.view)
        print(to_halfblocks(image[y0:y1, x0:x1], args.width))
    return 0


def _read(args: argparse.Namespace) -> int:
    from c4drake.perceive.render import load_png
    from c4drake.perceive.vision import read_board
    result = read_board(load_png(args.image), view=args.view)
    if args.json:
        print(json.dumps(result.to_json()))
    elif result.confident:
        print("\n".join(result.board.to_text()))
    else:
        print(f"not sure: {result.reason}", file=sys.stderr)
    return 0 if result.confident else 1
