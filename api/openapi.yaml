openapi: 3.1.0
info:
  title: semcell HTTP API
  version: 0.1.0
  description: |
    The API behind `semcell serve` and its web page. One work cell per server.

    The server follows a state machine (`idle`, `surveying`, `ready`, `reconstructing`,
    `error`). One job (survey or reconstruction) runs at a time: a job request while one
    runs is refused with 409 (not queued); `GET /api/state` says what may start now.
    Job requests answer 202 at once, or 200 when the job has finished with `?wait=true`.

    Errors are JSON `{"error": "<message>"}` with a 4xx/5xx status: 400 malformed body,
    403 path outside the cell directory and data roots, 404 unknown route / missing
    result / missing relation, 405 wrong method, 409 busy or no survey yet, 413 body
    over the limit (32 MiB by default), 415 unsupported content type, 422 invalid field
    or unknown label, 500 engine failure.

    3D values are in the camera frame of the processed frame (x right, y down,
    z forward), metres. Boxes are image pixels `[x0, x1) x [y0, y1)`.
servers:
  - url: http://127.0.0.1:8080
paths:
  /api/state:
    get:
      summary: The state machine's phase, what may start now, the job's progress.
      responses:
        "200":
          description: The state.
          content:
            application/json:
              schema: { $ref: "#/components/schemas/State" }
  /api/cell:
    get:
      summary: What the cell's service runs on (perception and data), shown in the page's header.
      responses:
        "200":
          description: The cell.
          content:
            application/json:
              schema:
                type: object
                properties:
                  cell: { type: string, description: The cell directory. }
                  perception: { type: string, description: "What perceives, e.g. the detector and segmenter, or the synthetic cell's oracle." }
                  data: { type: string, description: Where the frames come from. }
                  note: { type: [string, "null"], description: Why this perception was chosen when it was not asked for. }
  /api/survey:
    post:
      summary: Start an offline survey of the static objects.
      parameters:
        - $ref: "#/components/parameters/Wait"
      requestBody:
        $ref: "#/components/requestBodies/Job"
      responses:
        "202": { $ref: "#/components/responses/Started" }
        "200": { $ref: "#/components/responses/Finished" }
        "400": { $ref: "#/components/responses/Error" }
        "403": { $ref: "#/components/responses/Error" }
        "409": { $ref: "#/components/responses/Error" }
        "413": { $ref: "#/components/responses/Error" }
        "422": { $ref: "#/components/responses/Error" }
  /api/reconstruct:
    post:
      summary: Start an online reconstruction, for one object or every object of the ontology.
      description: Needs a survey (409 otherwise). An object not found is an answer with `found false`.
      parameters:
        - $ref: "#/components/parameters/Wait"
      requestBody:
        $ref: "#/components/requestBodies/Job"
      responses:
        "202": { $ref: "#/components/responses/Started" }
        "200": { $ref: "#/components/responses/Finished" }
        "400": { $ref: "#/components/responses/Error" }
        "403": { $ref: "#/components/responses/Error" }
        "409": { $ref: "#/components/responses/Error" }
        "413": { $ref: "#/components/responses/Error" }
        "422": { $ref: "#/components/responses/Error" }
  /api/labels:
    get:
      summary: The models' label lists.
      responses:
        "200":
          description: Static and dynamic labels.
          content:
            application/json:
              schema:
                type: object
                properties:
                  static_objects: { type: array, items: { type: string } }
                  dynamic_objects: { type: array, items: { type: string } }
  /api/frames:
    get:
      summary: Frames the server can read without an upload (the page's frame picker).
      responses:
        "200":
          description: Frame options.
          content:
            application/json:
              schema:
                type: array
                items:
                  type: object
                  properties:
                    title: { type: string }
                    frame: { $ref: "#/components/schemas/FrameRef" }
  /api/ontology:
    get:
      summary: The ontology's relations.
      responses:
        "200": { $ref: "#/components/responses/Ontology" }
    put:
      summary: Set the relation of a dynamic object (replaces its relation, or appends).
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/Relation" }
      responses:
        "200": { $ref: "#/components/responses/Ontology" }
        "400": { $ref: "#/components/responses/Error" }
        "413": { $ref: "#/components/responses/Error" }
        "422": { $ref: "#/components/responses/Error" }
  /api/ontology/{dynamic}:
    delete:
      summary: Remove the relation of a dynamic object.
      parameters:
        - { name: dynamic, in: path, required: true, schema: { type: string } }
      responses:
        "200": { $ref: "#/components/responses/Ontology" }
        "404": { $ref: "#/components/responses/Error" }
  /api/results/{kind}:
    get:
      summary: The last survey or online result as JSON (answers, objects, detections, legend).
      parameters:
        - $ref: "#/components/parameters/Kind"
      responses:
        "200":
          description: The result, with `scene` (points, leaves, legend) and `files` (URLs).
          content:
            application/json:
              schema: { type: object }
        "404": { $ref: "#/components/responses/Error" }
  /api/results/{kind}/{file}:
    get:
      summary: A file of the last result.
      description: |
        `detections.png` (boxes), `masks.png` (label overlay), `labels.png` (16-bit class
        ids), `cloud.ply` (binary little-endian PLY: float x y z, uchar red green blue,
        int label), `octree.json` (`{resolution_m, leaves: [{center_m, size_m, label}]}`),
        `octree.bin` (20-byte little-endian records: f32 x, y, z, size; u16 label; u16 0).
      parameters:
        - $ref: "#/components/parameters/Kind"
        - name: file
          in: path
          required: true
          schema:
            enum: [detections.png, masks.png, labels.png, cloud.ply, octree.json, octree.bin]
      responses:
        "200":
          description: The file.
          content:
            image/png: {}
            application/octet-stream: {}
            application/json: {}
        "404": { $ref: "#/components/responses/Error" }
  /api/live:
    get:
      summary: The cell's live map (what `semcell live` saved in <cell>/live).
      description: |
        Always 200, so a page can poll a cell that has none yet: `{available: false}`, or
        `{available: true, version, frames, resolution_m, leaves, occupied_leaves,
        classes: [{id, name, color}], instances: [{id, class, state, centroid_world,
        extent_m, oriented_box: {center_world, yaw, half_extent}, cells,
        first_seen_frame, last_seen_frame, last_seen_s, observations, moved_from_world}],
        leaves_url}`. World frame of the posed frames (z up), metres. `version` changes
        whenever the saved map does.
      responses:
        "200":
          description: The live map, or that there is none.
          content:
            application/json:
              schema: { type: object }
        "500": { $ref: "#/components/responses/Error" }
  /api/live/leaves.bin:
    get:
      summary: The live map's occupied leaves.
      description: |
        20-byte little-endian records (f32 x, y, z, size; u16 label; u16 0), world frame,
        labels as in `/api/live`'s `classes` (0 = unlabelled).
      responses:
        "200": { description: The leaves., content: { application/octet-stream: {} } }
        "404": { $ref: "#/components/responses/Error" }
  /api/openapi.yaml:
    get:
      summary: This description.
      responses:
        "200": { description: OpenAPI YAML, content: { application/yaml: {} } }
  /:
    get:
      summary: The operator page.
      responses:
        "200": { description: HTML, content: { text/html: {} } }
  /assets/{file}:
    get:
      summary: The page's script and style sheet (embedded in the binary).
      parameters:
        - name: file
          in: path
          required: true
          schema: { enum: [app.js, app.css] }
      responses:
        "200": { description: The asset. }
        "404": { $ref: "#/components/responses/Error" }
components:
  parameters:
    Wait:
      name: wait
      in: query
      description: Answer when the job has finished (200) instead of at once (202).
      schema: { type: boolean, default: false }
    Kind:
      name: kind
      in: path
      required: true
      schema: { enum: [survey, online] }
  requestBodies:
    Job:
      description: |
        Empty (the server's current frame), JSON, or a multipart upload with files
        `color` (8-bit PNG) and `depth` (16-bit greyscale PNG, same size) and optional
        text fields `intrinsics` (JSON: fx, fy, cx, cy, width, height), `depth_scale`
        (units per metre) and `object` (reconstruction only).
      content:
        application/json:
          schema:
            type: object
            additionalProperties: false
            properties:
              frame: { $ref: "#/components/schemas/FrameRef" }
              object: { type: string, description: A dynamic label (reconstruction only). }
        multipart/form-data:
          schema:
            type: object
            required: [color, depth]
            properties:
              color: { type: string, format: binary }
              depth: { type: string, format: binary }
              intrinsics: { type: string }
              depth_scale: { type: string }
              object: { type: string }
  responses:
    Started:
      description: The job started; the state is `surveying` or `reconstructing`.
      content:
        application/json:
          schema: { $ref: "#/components/schemas/State" }
    Finished:
      description: With `?wait=true`, the state after the job (`ready` or `error`).
      content:
        application/json:
          schema: { $ref: "#/components/schemas/State" }
    Ontology:
      description: All relations after the call.
      content:
        application/json:
          schema:
            type: object
            properties:
              ontologies: { type: array, items: { $ref: "#/components/schemas/Relation" } }
    Error:
      description: The request was refused or failed.
      content:
        application/json:
          schema:
            type: object
            required: [error]
            properties:
              error: { type: string }
  schemas:
    State:
      type: object
      properties:
        phase: { enum: [idle, surveying, ready, reconstructing, error] }
        message: { type: [string, "null"], description: The last failure, in `error`. }
        survey_available: { type: boolean }
        online_available: { type: boolean }
        can_survey: { type: boolean }
        can_reconstruct: { type: boolean }
        job:
          type: [object, "null"]
          properties:
            kind: { enum: [survey, reconstruct] }
            object: { type: [string, "null"] }
            running: { type: boolean }
            elapsed_secs: { type: number, description: Seconds it has run (once ended how long it ran). }
            progress:
              type: object
              properties:
                fraction: { type: number, minimum: 0, maximum: 1 }
                stage: { type: string }
        jobs_started: { type: integer }
        jobs_finished: { type: integer }
    Relation:
      type: object
      additionalProperties: false
      required: [dynamic, static, task]
      properties:
        dynamic: { type: string, description: A dynamic label (tool). }
        static: { type: string, description: A static label (where it lives). }
        task: { type: string, maxLength: 80 }
    FrameRef:
      description: Relative paths resolve against the cell directory, then each data root.
      oneOf:
        - type: object
          properties: { kind: { const: current } }
        - type: object
          required: [kind, path]
          properties:
            kind: { const: dataset }
            path: { type: string }
            index: { type: integer, minimum: 0, default: 0 }
        - type: object
          required: [kind, color, depth]
          properties:
            kind: { const: files }
            color: { type: string }
            depth: { type: string }
            intrinsics: { type: string }
            depth_scale: { type: number, exclusiveMinimum: 0 }
