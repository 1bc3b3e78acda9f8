//! `semcell ontology`: edit and query the ontology file (which tool lives on which static
//! object, for which task).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use semcell_ontology::{cell_file, Ontology, Relation, SetOutcome};

use crate::exit::{bad_input, ResultExt};

/// The file has the design's shape, one relation per dynamic object:
///   {"ontologies": [{"dynamic": "screwdriver", "static": "table", "task": "screwing"}]}
/// Every command takes `--file FILE` or `--cell DIR` (meaning DIR/ontology.json).
/// Writes are atomic; a malformed file is reported (exit code 2) and left untouched.
const HELP: &str = "\
The file has the design's shape, one relation per dynamic object:
  {\"ontologies\": [{\"dynamic\": \"screwdriver\", \"static\": \"table\", \"task\": \"screwing\"}]}
Every command takes --file FILE or --cell DIR (meaning DIR/ontology.json). Writes are
atomic; a malformed file is reported (exit code 2) and left untouched.

Examples:
  semcell ontology set screwdriver --on table --task screwing --cell cell/
  semcell ontology set cup --on \"dining table\" --task drinking --file ontology.json
  semcell ontology set screwdriver --on shelf --task screwing --cell cell/   # replaces
  semcell ontology list --cell cell/
  semcell ontology list --on table --cell cell/           # what lives on tables
  semcell ontology list --dynamic cup --json --cell cell/
  semcell ontology remove cup --file ontology.json
  semcell ontology check --labels models/coco80.txt --label surface --cell cell/";

/// Arguments of `semcell ontology`.
#[derive(Debug, clap::Args)]
#[command(after_help = HELP)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Relate a dynamic object to a static object and a task (replaces its old relation).
    Set(SetArgs),
    /// Remove a dynamic object's relation.
    Remove(RemoveArgs),
    /// List relations, optionally only one dynamic object's or one static object's.
    List(ListArgs),
    /// Validate the file; warn about names that no given label list contains.
    Check(CheckArgs),
}

/// Which ontology file: `--file FILE` or `--cell DIR`.
#[derive(Debug, clap::Args)]
#[group(required = true, multiple = false)]
struct Target {
    /// The ontology JSON file.
    #[arg(long, value_name = "FILE")]
    file: Option<PathBuf>,
    /// A cell directory; its ontology is DIR/ontology.json.
    #[arg(long, value_name = "DIR")]
    cell: Option<PathBuf>,
}

impl Target {
    fn path(&self) -> PathBuf {
        match (&self.file, &self.cell) {
            (Some(f), _) => f.clone(),
            (None, Some(d)) => cell_file(d),
            // clap's group makes one of them required.
            (None, None) => unreachable!("clap requires --file or --cell"),
        }
    }
}

/// Label lists to check names against.
#[derive(Debug, clap::Args)]
struct Labels {
    /// A label file (one label per line, e.g. a detector's models/coco80.txt); repeatable.
    #[arg(long = "labels", value_name = "FILE")]
    files: Vec<PathBuf>,
    /// One more known label (e.g. `surface`); repeatable.
    #[arg(long = "label", value_name = "NAME")]
    names: Vec<String>,
}

impl Labels {
    /// The known labels, or `None` when none were given (no check).
    fn load(&self) -> anyhow::Result<Option<Vec<String>>> {
        if self.files.is_empty() && self.names.is_empty() {
            return Ok(None);
        }
        let mut known = self.names.clone();
        for path in &self.files {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading label file {path:?}"))
                .bad_input()?;
            known.extend(
                text.lines()
                    .map(str::trim)
                    .filter(|l| !l.is_empty())
                    .map(String::from),
            );
        }
        Ok(Some(known))
    }
}

#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  semcell ontology set screwdriver --on table --task screwing --cell cell/
  semcell ontology set cup --on \"dining table\" --task drinking --file ontology.json
  semcell ontology set keyboard --on surface --task typing --cell cell/ \\
      --labels models/coco80.txt --label surface      # warns about unknown names")]
struct SetArgs {
    /// The dynamic object (tool or part), e.g. `screwdriver`.
    dynamic: String,
    /// The static object it lives on or in, e.g. `table`, `shelf`, `surface`.
    #[arg(long = "on", visible_alias = "static", value_name = "STATIC")]
    static_object: String,
    /// The task it serves, e.g. `screwing`.
    #[arg(long)]
    task: String,
    #[command(flatten)]
    target: Target,
    #[command(flatten)]
    labels: Labels,
}

#[derive(Debug, clap::Args)]
#[command(after_help = "Example:
  semcell ontology remove cup --cell cell/")]
struct RemoveArgs {
    /// The dynamic object whose relation to remove.
    dynamic: String,
    #[command(flatten)]
    target: Target,
}

#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  semcell ontology list --cell cell/
  semcell ontology list --on table --cell cell/       # the tools that live on tables
  semcell ontology list --dynamic cup --cell cell/    # where the cup lives, and its task
  semcell ontology list --json --file ontology.json")]
struct ListArgs {
    /// Only this dynamic object's relation (its static object and task).
    #[arg(long, value_name = "DYNAMIC")]
    dynamic: Option<String>,
    /// Only the dynamic objects that live on this static object.
    #[arg(long = "on", visible_alias = "static", value_name = "STATIC")]
    static_object: Option<String>,
    /// Print the relations as the ontology's JSON instead of a table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    target: Target,
}

#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  semcell ontology check --cell cell/
  semcell ontology check --labels models/coco80.txt --label surface --cell cell/
  semcell ontology check --strict --labels models/coco80.txt --file ontology.json")]
struct CheckArgs {
    #[command(flatten)]
    labels: Labels,
    /// Treat unknown-label warnings as errors (exit code 2).
    #[arg(long)]
    strict: bool,
    #[command(flatten)]
    target: Target,
}

/// Runs `semcell ontology`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.command {
        Command::Set(a) => set(a),
        Command::Remove(a) => remove(a),
        Command::List(a) => list(a),
        Command::Check(a) => check(a),
    }
}

fn set(args: SetArgs) -> anyhow::Result<ExitCode> {
    let path = args.target.path();
    let relation = Relation::new(&args.dynamic, &args.static_object, &args.task)
        .map_err(|p| bad_input(anyhow::anyhow!("relation for {:?}: {p}", args.dynamic)))?;
    let known = args.labels.load()?;
    let mut ontology = Ontology::load_or_empty(&path).bad_input()?;
    let outcome = ontology.set(relation.clone());
    if outcome != SetOutcome::Unchanged {
        ontology.save(&path)?;
    }
    match outcome {
        SetOutcome::Added => println!("added {relation} to {}", path.display()),
        SetOutcome::Replaced(old) => {
            println!("replaced {old} with {relation} in {}", path.display())
        }
        SetOutcome::Unchanged => println!("{relation} already in {}", path.display()),
    }
    if let Some(known) = known {
        let single = Ontology::from_relations([relation]).bad_input()?;
        warn_unknown(&single, &known, &path);
    }
    Ok(ExitCode::SUCCESS)
}

fn remove(args: RemoveArgs) -> anyhow::Result<ExitCode> {
    let path = args.target.path();
    let mut ontology = Ontology::load(&path).bad_input()?;
    let Some(old) = ontology.remove(&args.dynamic) else {
        return Err(bad_input(anyhow::anyhow!(
            "ontology {path:?}: no relation for dynamic object {:?} (it has: {})",
            args.dynamic,
            ontology.dynamics().join(", ")
        )));
    };
    ontology.save(&path)?;
    println!("removed {old} from {}", path.display());
    Ok(ExitCode::SUCCESS)
}

fn list(args: ListArgs) -> anyhow::Result<ExitCode> {
    let path = args.target.path();
    let ontology = Ontology::load(&path).bad_input()?;
    let selected: Vec<Relation> = ontology
        .relations()
        .iter()
        .filter(|r| args.dynamic.as_ref().is_none_or(|d| &r.dynamic == d))
        .filter(|r| {
            args.static_object
                .as_ref()
                .is_none_or(|s| &r.static_object == s)
        })
        .cloned()
        .collect();
    if args.json {
        // Selected relations of a valid ontology are a valid ontology.
        let out = Ontology::from_relations(selected).bad_input()?;
        print!("{}", out.to_json_string());
        return Ok(ExitCode::SUCCESS);
    }
    if let (Some(d), true) = (&args.dynamic, selected.is_empty()) {
        return Err(bad_input(anyhow::anyhow!(
            "ontology {path:?}: no relation for dynamic object {d:?}"
        )));
    }
    print_table(&selected);
    Ok(ExitCode::SUCCESS)
}

fn check(args: CheckArgs) -> anyhow::Result<ExitCode> {
    let path = args.target.path();
    let known = args.labels.load()?;
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("reading ontology {path:?}"))
        .bad_input()?;
    let problems = Ontology::check_json_str(&text);
    if let Some(first) = problems.first() {
        for p in &problems[1..] {
            eprintln!("error: ontology {path:?}: {p}");
        }
        let more = match problems.len() {
            1 => String::new(),
            n => format!(" ({} more above)", n - 1),
        };
        return Err(bad_input(anyhow::anyhow!(
            "ontology {path:?}: {first}{more}"
        )));
    }
    let ontology = Ontology::from_json_str(&text).bad_input()?;
    let warnings = match &known {
        Some(known) => warn_unknown(&ontology, known, &path),
        None => {
            eprintln!("note: no --labels/--label given; names not checked against labels");
            0
        }
    };
    if args.strict && warnings > 0 {
        return Err(bad_input(anyhow::anyhow!(
            "ontology {path:?}: {warnings} name(s) not in the known labels (--strict)"
        )));
    }
    println!(
        "{}: {} relation(s), {} warning(s)",
        path.display(),
        ontology.len(),
        warnings
    );
    Ok(ExitCode::SUCCESS)
}

/// Prints one warning per unknown name, with the known labels; returns how many.
fn warn_unknown(ontology: &Ontology, known: &[String], path: &Path) -> usize {
    let unknown = ontology.unknown_names(known);
    for u in &unknown {
        eprintln!(
            "warning: ontology {path:?}: {u}; known labels: {}",
            known.join(", ")
        );
    }
    unknown.len()
}

fn print_table(relations: &[Relation]) {
    let w = |f: fn(&Relation) -> &str, title: &str| {
        relations
            .iter()
            .map(|r| f(r).chars().count())
            .chain([title.len()])
            .max()
            .unwrap_or(0)
    };
    let (wd, ws) = (
        w(|r| &r.dynamic, "dynamic"),
        w(|r| &r.static_object, "static"),
    );
    println!("{:wd$}  {:ws$}  task", "dynamic", "static");
    for r in relations {
        println!("{:wd$}  {:ws$}  {}", r.dynamic, r.static_object, r.task);
    }
}
