#!/usr/bin/python3
"""Writes index.html and index.md into a folder of pictures, one section per picture.

  make_index.py FOLDER --title TITLE IMAGE=CAPTION...

IMAGE is relative to FOLDER and must exist (a missing picture is an error, exit 2,
so a demo cannot end with a broken index). CAPTION '@DATASET.h5:N' stands for the
case N of that dataset described from its /summary row.
"""
import argparse
import html
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def case_caption(reference):
    """'@dir/file.h5:N' -> 'file.h5 case N: 80 km/h on dry, gap 17.2 m, obstacle 0 km/h: success'."""
    import swerve_data as sd
    path, _, index = reference[1:].rpartition(":")
    ds = sd.load(path)
    try:
        indices = ds.case_indices
        if not index.isdigit() or int(index) not in indices:
            raise sd.DatasetError(f"{path}: no case '{index}'")
        row = ds.summary[indices.index(int(index))]
        text = lambda name: sd.summary_text(row, name)  # noqa: E731
        obstacle = f"obstacle {float(row['obstacle_speed_kmh']):g} km/h"
        if float(row["obstacle_decel_mps2"]) > 0.0:
            obstacle += f" braking at {float(row['obstacle_decel_mps2']):g} m/s²"
        return (f"{os.path.basename(path)} case {index}: {float(row['speed_kmh']):g} km/h on {text('surface')}, gap "
                f"{float(row['gap_m']):.1f} m, {obstacle}: {text('outcome')}")
    finally:
        ds.close()


def main(argv=None):
    p = argparse.ArgumentParser(prog="make_index", description="index.html and index.md for a folder of pictures")
    p.add_argument("folder")
    p.add_argument("--title", default="swerve plots")
    p.add_argument("entries", nargs="+", metavar="IMAGE=CAPTION")
    args = p.parse_args(argv)
    entries = []
    for e in args.entries:
        image, sep, caption = e.partition("=")
        if not sep or not image:
            print(f"make_index: error: '{e}': expected IMAGE=CAPTION", file=sys.stderr)
            return 2
        if not os.path.isfile(os.path.join(args.folder, image)):
            print(f"make_index: error: {os.path.join(args.folder, image)}: no such picture", file=sys.stderr)
            return 2
        caption = caption.strip()
        if caption.startswith("@"):
            import swerve_data as sd
            try:
                caption = case_caption(caption)
            except sd.DatasetError as err:
                print(f"make_index: error: {err}", file=sys.stderr)
                return 2
        entries.append((image, caption or image))

    page = [f"<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(args.title)}</title>",
            "<style>body{font-family:sans-serif;max-width:1700px;margin:auto;padding:1em}"
            "img{max-width:100%;border:1px solid #ccc}</style></head><body>",
            f"<h1>{html.escape(args.title)}</h1>", "<ul>"]
    page += [f"<li><a href=\"#p{k}\">{html.escape(c)}</a></li>" for k, (_, c) in enumerate(entries)]
    page.append("</ul>")
    for k, (image, caption) in enumerate(entries):
        src = html.escape(image, quote=True)
        page.append(f"<h2 id=\"p{k}\">{html.escape(caption)}</h2><a href=\"{src}\"><img src=\"{src}\" alt=\"{src}\"></a>")
    page.append("</body></html>\n")
    with open(os.path.join(args.folder, "index.html"), "w") as f:
        f.write("\n".join(page))

    md = [f"# {args.title}", ""]
    for image, caption in entries:
        md += [f"## {caption}", "", f"![{caption}]({image.replace(' ', '%20')})", ""]
    with open(os.path.join(args.folder, "index.md"), "w") as f:
        f.write("\n".join(md))
    print(f"wrote {os.path.join(args.folder, 'index.html')} and index.md ({len(entries)} pictures)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
