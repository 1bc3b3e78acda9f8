//! `semcell dataset`: labelled image datasets (boxes, instance masks) in YOLO,
//! ultralytics, labelme, VOC and COCO: convert, stats, check, split, merge, map.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use semcell_io::labels::{self, ops, Format, LabelSet, ReadOptions};

use crate::exit::{bad_input, ResultExt};

const HELP: &str = "\
Formats (FMT): yolo (Darknet / YOLO_mark: obj.names, obj.data, img/*.txt), ultralytics
(data.yaml, SPLIT/images + SPLIT/labels, boxes or polygons), labelme (a folder of
.json), voc (JPEGImages, Annotations, SegmentationClass/Object, class_names.txt), coco
(a folder with annotations.json + JPEGImages, or the .json file).
Output folders are written whole or not at all. Problems of the input (bad lines,
coordinates out of range, unknown classes, missing images, duplicates) stop convert,
split, merge and map with the first one (exit code 2); `check` lists them all.

Examples:
  semcell dataset convert --from labelme --to voc --classes labels.txt data_annotated/ voc/
  semcell dataset convert --from yolo --to coco data/ coco/
  semcell dataset stats --format ultralytics ../shared/data/tools/rokey
  semcell dataset check --format yolo data/          # exit code 2 when problems
  semcell dataset split --format labelme in/ out/ --parts train=0.8,valid=0.2 --seed 1
  semcell dataset merge --format yolo --to coco --out all/ a/ b/
  semcell dataset map --format coco in/ out/ --rename Hammer=hammer --drop Hand
  semcell dataset crops --format ultralytics ../shared/data/tools/rokey crops/ --size 257
  semcell dataset synth synth-views/ --train-seeds 1..=18 --valid-seeds 19..=20";

/// Arguments of `semcell dataset`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP, verbatim_doc_comment)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Convert a dataset from one format to another.
    Convert(ConvertArgs),
    /// Classes, instance counts, box and image sizes, splits.
    Stats(StatsArgs),
    /// List every problem with its file and line (exit code 2 when there are any).
    Check(InputArgs),
    /// Split into parts, seeded, keeping augmented copies of a photo together.
    Split(SplitArgs),
    /// Merge datasets (classes joined by name) into one.
    Merge(MergeArgs),
    /// Rename, merge or drop classes.
    Map(MapArgs),
    /// The segmenter's training set: each labelled mask cut out with a margin, resized
    /// to the segmenter's input, as image + VOC palette mask pairs.
    Crops(CropsArgs),
    /// Rendered synthetic cells as a detection dataset (train and valid splits by seed).
    Synth(super::dataset_synth::SynthArgs),
}

#[derive(Debug, clap::Args)]
struct CropsArgs {
    #[command(flatten)]
    input: InputArgs,
    /// The output folder (JPEGImages/, SegmentationClass/, class_names.txt, crops.json).
    output: PathBuf,
    /// Output side in pixels (the segmenter's input; DeepLabV3: 257).
    #[arg(long, default_value_t = 257)]
    size: u32,
    /// Margin on each side, as a fraction of the box's width and height.
    #[arg(long, default_value_t = 0.1)]
    margin: f32,
}

#[derive(Debug, clap::Args)]
struct InputArgs {
    /// The input's format.
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    format: Format,
    /// The dataset folder (or COCO file).
    input: PathBuf,
    /// Class list (one name a line; labelme's labels.txt with `__ignore__` and
    /// `_background_` works): fixes the class order, other names are problems.
    #[arg(long, value_name = "FILE")]
    classes: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
struct ConvertArgs {
    /// The input's format.
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    from: Format,
    /// The output's format.
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    to: Format,
    /// The dataset folder (or COCO file).
    input: PathBuf,
    /// The output folder (replaced whole).
    output: PathBuf,
    /// Class list, as for `check`.
    #[arg(long, value_name = "FILE")]
    classes: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
struct StatsArgs {
    #[command(flatten)]
    input: InputArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, clap::Args)]
struct SplitArgs {
    #[command(flatten)]
    input: InputArgs,
    /// The output folder: one sub-folder per part (or, for ultralytics, one dataset
    /// with the parts as its splits).
    output: PathBuf,
    /// Parts and their weights.
    #[arg(long, value_name = "NAME=W,...", default_value = "train=0.8,valid=0.2")]
    parts: String,
    /// Seed of the shuffle of source photos.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// The output's format (default: the input's).
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    to: Option<Format>,
}

#[derive(Debug, clap::Args)]
struct MergeArgs {
    /// The inputs' format.
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    format: Format,
    /// The output's format (default: the inputs').
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    to: Option<Format>,
    /// The output folder.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// The datasets to merge.
    #[arg(required = true, num_args = 2..)]
    inputs: Vec<PathBuf>,
}

#[derive(Debug, clap::Args)]
struct MapArgs {
    #[command(flatten)]
    input: InputArgs,
    /// The output folder.
    output: PathBuf,
    /// `OLD=NEW`: rename a class (onto an existing name: merge the two); repeatable.
    #[arg(long, value_name = "OLD=NEW")]
    rename: Vec<String>,
    /// Drop a class and its objects; repeatable.
    #[arg(long, value_name = "NAME")]
    drop: Vec<String>,
    /// The output's format (default: the input's).
    #[arg(long, value_name = "FMT", value_parser = parse_format)]
    to: Option<Format>,
}

fn parse_format(s: &str) -> Result<Format, String> {
    Format::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Format::ALL.iter().map(|(n, _)| *n).collect();
        format!("unknown format {s:?} (one of {})", names.join(", "))
    })
}

/// Runs `semcell dataset`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.command {
        Command::Convert(a) => {
            let set = read_clean(a.from, &a.input, a.classes.as_deref())?;
            write(a.to, &set, &a.output)?;
            println!(
                "{} images, {} classes: {} -> {} {}",
                set.images.len(),
                set.classes.len(),
                a.from.name(),
                a.to.name(),
                a.output.display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Stats(a) => {
            let (set, problems) = read(&a.input)?;
            let stats = ops::Stats::of(&set);
            if a.json {
                println!("{}", serde_json::to_string_pretty(&stats)?);
            } else {
                print!("{stats}");
            }
            if !problems.is_empty() {
                eprintln!(
                    "warning: {} problems; `semcell dataset check` lists them",
                    problems.len()
                );
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Synth(a) => super::dataset_synth::run(a),
        Command::Check(a) => {
            let (set, problems) = read(&a)?;
            for p in &problems {
                println!("{p}");
            }
            let objects: usize = set.images.iter().map(|i| i.objects.len()).sum();
            if problems.is_empty() {
                println!(
                    "ok: {} images, {objects} objects, {} classes",
                    set.images.len(),
                    set.classes.len()
                );
                Ok(ExitCode::SUCCESS)
            } else {
                eprintln!(
                    "{} problems in {} ({} images read)",
                    problems.len(),
                    a.input.display(),
                    set.images.len()
                );
                Ok(ExitCode::from(2))
            }
        }
        Command::Split(a) => {
            let parts = parse_parts(&a.parts).bad_input()?;
            let set = read_clean(a.input.format, &a.input.input, a.input.classes.as_deref())?;
            let to = a.to.unwrap_or(a.input.format);
            let split = ops::split(&set, &parts, a.seed);
            let counts: Vec<String> = parts
                .iter()
                .zip(&split)
                .map(|((n, _), s)| format!("{n} {}", s.images.len()))
                .collect();
            if to == Format::Ultralytics {
                write(to, &ops::merge(&split), &a.output)?;
            } else {
                semcell_io::atomic_dir(&a.output, |dir| {
                    for ((name, _), part) in parts.iter().zip(&split) {
                        labels::write(to, part, &dir.join(name))?;
                    }
                    Ok::<_, semcell_io::IoError>(())
                })
                .with_context(|| format!("writing {}", a.output.display()))?;
            }
            println!("{} (seed {})", counts.join(", "), a.seed);
            Ok(ExitCode::SUCCESS)
        }
        Command::Merge(a) => {
            let sets = a
                .inputs
                .iter()
                .map(|i| read_clean(a.format, i, None))
                .collect::<anyhow::Result<Vec<_>>>()?;
            let merged = ops::merge(&sets);
            write(a.to.unwrap_or(a.format), &merged, &a.out)?;
            println!(
                "{} images, {} classes -> {}",
                merged.images.len(),
                merged.classes.len(),
                a.out.display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Crops(a) => {
            if a.size == 0 || !(0.0..=10.0).contains(&a.margin) {
                return Err(bad_input(anyhow::anyhow!(
                    "--size must be positive and --margin in 0..=10 (got {} and {})",
                    a.size,
                    a.margin
                )));
            }
            let set = read_clean(a.input.format, &a.input.input, a.input.classes.as_deref())?;
            let config = semcell_perception::crops::CropConfig {
                size: a.size,
                margin_frac: a.margin,
            };
            let count = semcell_perception::crops::write_crops(&set, &config, &a.output)
                .with_context(|| format!("writing crops to {}", a.output.display()))?;
            println!(
                "{} crops of {}x{} ({} objects without a mask, {} outside their image) -> {}",
                count.crops,
                a.size,
                a.size,
                count.without_mask,
                count.outside,
                a.output.display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Map(a) => {
            let mut map: Vec<(String, Option<String>)> = Vec::new();
            for r in &a.rename {
                let (old, new) = r
                    .split_once('=')
                    .filter(|(o, n)| !o.is_empty() && !n.is_empty())
                    .ok_or_else(|| {
                        bad_input(anyhow::anyhow!("--rename {r:?}: expected OLD=NEW"))
                    })?;
                map.push((old.to_string(), Some(new.to_string())));
            }
            map.extend(a.drop.iter().map(|d| (d.clone(), None)));
            let set = read_clean(a.input.format, &a.input.input, a.input.classes.as_deref())?;
            let mapped = ops::map_classes(&set, &map)
                .map_err(|e| bad_input(anyhow::anyhow!("{}: {e}", a.input.input.display())))?;
            write(a.to.unwrap_or(a.input.format), &mapped, &a.output)?;
            println!("classes: {}", mapped.classes.join(", "));
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn options(classes: Option<&Path>) -> anyhow::Result<ReadOptions> {
    let classes = match classes {
        Some(p) => Some(labels::read_class_names(p).bad_input()?),
        None => None,
    };
    Ok(ReadOptions { classes })
}

fn read(a: &InputArgs) -> anyhow::Result<(LabelSet, Vec<labels::Problem>)> {
    let options = options(a.classes.as_deref())?;
    labels::read(a.format, &a.input, &options).bad_input()
}

/// Reads a dataset that must have no problems: the first one is the error.
fn read_clean(format: Format, input: &Path, classes: Option<&Path>) -> anyhow::Result<LabelSet> {
    let (set, problems) = labels::read(format, input, &options(classes)?).bad_input()?;
    if let Some(first) = problems.first() {
        let more = match problems.len() {
            1 => String::new(),
            n => format!(" (and {} more; `semcell dataset check` lists them)", n - 1),
        };
        return Err(bad_input(anyhow::anyhow!("{first}{more}")));
    }
    Ok(set)
}

fn write(format: Format, set: &LabelSet, out: &Path) -> anyhow::Result<()> {
    labels::write(format, set, out)
        .with_context(|| format!("writing {} dataset {}", format.name(), out.display()))
}

/// `train=0.8,valid=0.2` to its parts.
fn parse_parts(s: &str) -> anyhow::Result<Vec<(String, f64)>> {
    let parts = s
        .split(',')
        .map(|p| {
            let (name, w) = p
                .split_once('=')
                .with_context(|| format!("--parts {p:?}: expected NAME=WEIGHT"))?;
            let w: f64 = w
                .trim()
                .parse()
                .ok()
                .filter(|w: &f64| w.is_finite() && *w > 0.0)
                .with_context(|| format!("--parts {p:?}: the weight must be a positive number"))?;
            Ok((name.trim().to_string(), w))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    if parts.len() < 2 {
        anyhow::bail!("--parts {s:?}: at least two parts");
    }
    Ok(parts)
}
