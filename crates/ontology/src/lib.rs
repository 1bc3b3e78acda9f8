//! semcell-ontology: The semcell ontology: which static object each dynamic object (tool) is found on, and for which task.
